#include "probebake/formats/env_map_file.h"

#include <filesystem>

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/dds.h"
#include "probebake/formats/ktx2.h"
#include "probebake/formats/texture_file.h"
#include "probebake/resample/resample.h"
#include "probebake/sphere/cube.h"

namespace probebake {
namespace fs = std::filesystem;
namespace {

// The storages' table: how each is named and which layout and atlas it holds. A new layout adds
// its row here too (and its recognition below if a file's shape can tell it).
struct StorageTraits {  // NOLINT(clang-analyzer-optin.performance.Padding): ten constexpr rows, fields in reading order
  EnvStorage storage;
  const char* name;
  Layout layout;
  std::optional<CubeAtlas> atlas;
};
constexpr StorageTraits kStorages[] = {
    {EnvStorage::LatLong, "latlong", Layout::LatLong, std::nullopt}, {EnvStorage::MirrorBall, "mirrorball", Layout::MirrorBall, std::nullopt},
    {EnvStorage::Angular, "angular", Layout::Angular, std::nullopt}, {EnvStorage::Octahedral, "octahedral", Layout::Octahedral, std::nullopt},
    {EnvStorage::Cube, "cube", Layout::Cube, std::nullopt},          {EnvStorage::HCross, "hcross", Layout::Cube, CubeAtlas::HCross},
    {EnvStorage::VCross, "vcross", Layout::Cube, CubeAtlas::VCross}, {EnvStorage::HStrip, "hstrip", Layout::Cube, CubeAtlas::HStrip},
    {EnvStorage::VStrip, "vstrip", Layout::Cube, CubeAtlas::VStrip}, {EnvStorage::Faces, "faces", Layout::Cube, std::nullopt},
};

constexpr bool StoragesInEnumOrder() {
  for (size_t k = 0; k < std::size(kStorages); ++k)
    if (size_t(kStorages[k].storage) != k) return false;
  return true;
}
static_assert(StoragesInEnumOrder(), "kStorages must list the storages in enum order: StorageTraitsOf indexes it");

const StorageTraits& StorageTraitsOf(EnvStorage s) { return kStorages[size_t(s)]; }

std::optional<CubeAtlas> AtlasOf(EnvStorage s) { return StorageTraitsOf(s).atlas; }

EnvStorage StorageOfAtlas(CubeAtlas a) {
  for (const StorageTraits& s : kStorages)
    if (s.atlas == a) return s.storage;
  return EnvStorage::HCross;
}

std::string SizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// NAME_px.EXT -> NAME.EXT when `path` is one of the six face files.
std::optional<std::string> FaceSetBase(const std::string& path) {
  const fs::path p(path);
  const std::string stem = p.stem().string();
  for (int f = 0; f < 6; ++f) {
    const std::string suffix = std::string("_") + CubeFaceName(CubeFace(f));
    if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
      return (p.parent_path() / (stem.substr(0, stem.size() - suffix.size()) + p.extension().string())).string();
  }
  return std::nullopt;
}

void CheckMapSize(const std::string& path, int w, int h) {
  if (w < 2 || h < 2) throw Error("cannot read '" + path + "': a " + SizeText(w, h) + " image is too small to be an environment map");
}

LoadedEnvMap ReadFaceFiles(const std::string& basePath, const EnvReadOptions& options) {
  LoadedEnvMap out;
  out.storage = EnvStorage::Faces;
  out.map.layout = Layout::Cube;
  for (const std::string& file : FaceFileNames(basePath)) {
    DecodedImage d = ReadImage(file, {options.colorspace});
    if (d.image.Width() != d.image.Height())
      throw Error("cannot read '" + file + "': cube face is " + SizeText(d.image.Width(), d.image.Height()) + ", not square");
    if (!out.map.faces.empty() && d.image.Width() != out.map.Width())
      throw Error("cannot read '" + file + "': face is " + SizeText(d.image.Width(), d.image.Height()) + " but " + out.files[0] + " is " +
                  SizeText(out.map.Width(), out.map.Height()));
    CheckMapSize(file, d.image.Width(), d.image.Height());
    if (out.files.empty()) out.info = d.info;
    out.files.push_back(file);
    out.map.faces.push_back(std::move(d.image));
  }
  out.info.faces = 6;
  return out;
}

}  // namespace

namespace {
LoadedEnvMap ReadEnvMapFile(const std::string& path, const EnvReadOptions& options);  // below ReadEnvMap, which wraps it
}  // namespace

const char* EnvStorageName(EnvStorage storage) { return StorageTraitsOf(storage).name; }

std::optional<EnvStorage> ParseEnvStorage(const std::string& name) {
  for (const auto& s : kStorages)
    if (name == s.name) return s.storage;
  return std::nullopt;
}

std::string EnvStorageNames() {
  std::string s;
  for (const auto& n : kStorages) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

Layout StorageLayout(EnvStorage storage) { return StorageTraitsOf(storage).layout; }

EnvStorage OutputStorage(ImageFormat format, std::optional<EnvStorage> to) {
  return to ? *to : (IsTextureFormat(format) ? EnvStorage::Cube : EnvStorage::LatLong);
}

bool IsAtlas(EnvStorage storage) { return AtlasOf(storage).has_value(); }

std::vector<std::string> FaceFileNames(const std::string& path) {
  const fs::path p(path);
  std::vector<std::string> names;
  names.reserve(6);
  for (int f = 0; f < 6; ++f)
    names.push_back((p.parent_path() / (p.stem().string() + "_" + CubeFaceName(CubeFace(f)) + p.extension().string())).string());
  return names;
}

LoadedEnvMap ReadEnvMap(const std::string& path, const EnvReadOptions& options) {
  try {
    return ReadEnvMapFile(path, options);
  } catch (const std::bad_alloc&) {
    throw Error("cannot read '" + path + "': out of memory decoding it (see --max-pixels)");
  } catch (const std::length_error& e) {
    throw Error("cannot read '" + path + "': " + e.what());
  }
}

namespace {

LoadedEnvMap ReadEnvMapFile(const std::string& path, const EnvReadOptions& options) {
  const auto format = ImageFormatFromPath(path);
  if (!format) throw Error("cannot read '" + path + "': unknown extension (known: " + KnownExtensions() + ")");

  // Six face files, named by one of them or by their common base name.
  const bool exists = fs::exists(path);
  if (options.from == EnvStorage::Faces || (!exists && fs::exists(FaceFileNames(path)[0]))) return ReadFaceFiles(path, options);
  if (const auto base = FaceSetBase(path);
      base && exists && fs::exists(FaceFileNames(*base)[0]) && (!options.from || options.from == EnvStorage::Faces))
    return ReadFaceFiles(*base, options);
  if (!exists) throw Error("cannot read '" + path + "': no such file");

  LoadedEnvMap out;
  out.files = {path};
  Image image;
  if (IsTextureFormat(*format)) {
    Texture tex = *format == ImageFormat::Ktx2 ? ReadKtx2(path) : ReadDds(path);
    out.info.container = ImageFormatName(*format);
    out.info.pixelType = Info(tex.format).name;
    out.info.width = tex.width;
    out.info.height = tex.height;
    out.info.channels = 4;
    out.info.levels = tex.LevelCount();
    out.info.faces = tex.faceCount;
    out.info.colorspace = tex.format == PixelFormat::Rgba8Srgb ? "sRGB" : "linear";
    if (tex.faceCount == 6) {
      if (options.from && *options.from != EnvStorage::Cube)
        throw Error("cannot read '" + path + "': it is a cube texture, not " + EnvStorageName(*options.from));
      CheckMapSize(path, tex.width, tex.height);
      out.storage = EnvStorage::Cube;
      out.map.layout = Layout::Cube;
      out.map.faces = std::move(tex.levels[0]);
      return out;
    }
    image = std::move(tex.levels[0][0]);
  } else {
    DecodedImage d = ReadImage(path, {options.colorspace});
    out.info = d.info;
    image = std::move(d.image);
  }

  const int w = image.Width(), h = image.Height();
  CheckMapSize(path, w, h);
  std::optional<EnvStorage> storage = options.from;
  if (!storage) {
    if (w == 2 * h) storage = EnvStorage::LatLong;
    else if (const auto atlas = RecogniseCubeAtlas(w, h)) storage = StorageOfAtlas(*atlas);
    else if (options.allowUnrecognised) {
      out.recognised = false;
      // A placeholder layout of the right shape; the caller reports the map as unrecognised.
      out.map.layout = w == h ? Layout::Octahedral : Layout::LatLong;
      out.map.faces.push_back(std::move(image));  // not `= {…}`: an initializer list copies
      return out;
    } else if (w == h)
      throw Error("cannot read '" + path + "': a square " + SizeText(w, h) +
                  " image may be a mirror ball, an angular map or an octahedral map: say which with --from mirrorball|angular|octahedral");
    else
      throw Error("cannot read '" + path + "': cannot recognise the layout of a " + SizeText(w, h) +
                  " image (lat-long is 2:1, crosses 4:3 or 3:4, strips 6:1 or 1:6): give --from");
  }
  out.storage = *storage;
  if (*storage == EnvStorage::Cube || *storage == EnvStorage::Faces)
    throw Error("cannot read '" + path + "': a 2-D image is not a cube texture; use --from hcross, vcross, hstrip or vstrip");
  if (const auto atlas = AtlasOf(*storage)) {
    int c, r;
    CubeAtlasCells(*atlas, c, r);
    if (w * r != h * c || w % c)
      throw Error("cannot read '" + path + "': a " + SizeText(w, h) + " image is not a " + EnvStorageName(*storage) + " (needs " + std::to_string(c) +
                  ":" + std::to_string(r) + " with square cells)");
    const CubeFaces faces = UnpackCubeAtlas(image, *atlas);
    out.info.faces = 6;
    out.map.layout = Layout::Cube;
    out.map.faces.assign(faces.begin(), faces.end());
    return out;
  }
  out.map.layout = StorageLayout(*storage);
  if (!Traits(out.map.layout).square) {
    if (w != 2 * h) out.warnings.push_back("'" + path + "' is " + SizeText(w, h) + ", not 2:1; reading it as lat-long anyway");
  } else if (w != h) {
    throw Error("cannot read '" + path + "': a " + std::string(EnvStorageName(*storage)) + " map must be square, this is " + SizeText(w, h));
  }
  out.map.faces.push_back(std::move(image));  // not `= {…}`: an initializer list copies
  return out;
}

Texture MakeTexture(EnvMap map, const EnvWriteOptions& options) {
  Texture tex;
  tex.format = options.textureFormat;
  tex.width = map.Width();
  tex.height = map.Height();
  tex.faceCount = map.FaceCount();
  tex.metadata = options.metadata;
  tex.levels.push_back(std::move(map.faces));
  // Mips by the same solid-angle footprint integral as any conversion (resample/resample.h).
  int maxLevels = 1;
  while ((std::max(tex.width, tex.height) >> maxLevels) >= 1) ++maxLevels;
  const int levels = options.mipLevels == 0 ? maxLevels : std::min(options.mipLevels, maxLevels);
  for (int l = 1; l < levels; ++l) {
    const int w = std::max(1, tex.width >> l), h = std::max(1, tex.height >> l);
    EnvMap previous;
    previous.layout = map.layout;
    previous.faces = tex.levels.back();
    // A 1-texel-wide level of a non-square layout cannot be resampled as that layout: box it.
    if (Traits(map.layout).square && w != h) break;
    tex.levels.push_back(Resample(previous, map.layout, w, h).faces);
  }
  return tex;
}

}  // namespace

std::vector<std::string> WriteEnvMap(const std::string& path, EnvMap map, const EnvWriteOptions& options) {
  const auto format = ImageFormatFromPath(path);
  if (!format) throw Error("cannot write '" + path + "': unknown extension (known: " + KnownExtensions() + ")");
  ImageWriteOptions imageOptions;
  imageOptions.exrPixelType = options.exrPixelType;
  imageOptions.colorspace = options.colorspace;
  imageOptions.metadata = options.metadata;

  if (options.storage == EnvStorage::Faces) {
    PROBEBAKE_CHECK(map.layout == Layout::Cube, "internal: faces output needs a cube map");
    PROBEBAKE_CHECK(!IsTextureFormat(*format), "cannot write '" + path + "': faces are six image files; use .exr, .hdr or .png");
    std::vector<std::string> names = FaceFileNames(path);
    std::vector<AtomicFile> files;
    files.reserve(names.size());
    for (const std::string& name : names) files.emplace_back(name);
    for (int f = 0; f < 6; ++f) WriteImage(files[f].TempPath(), map.faces[f], imageOptions, format);
    CommitTogether({&files[0], &files[1], &files[2], &files[3], &files[4], &files[5]});
    return names;
  }

  if (IsTextureFormat(*format)) {
    if (options.storage != EnvStorage::Cube && map.layout == Layout::Cube)
      throw Error("cannot write '" + path + "': KTX2 / DDS hold a cube or one 2-D map, not a " + EnvStorageName(options.storage) + " atlas");
    WriteTextureFile(path, MakeTexture(std::move(map), options));
    return {path};
  }
  if (options.storage == EnvStorage::Cube)
    throw Error("cannot write '" + path +
                "': a cube texture needs .ktx2 or .dds; for one image use --to hcross, vcross, hstrip or vstrip, or --to faces");
  if (const auto atlas = AtlasOf(options.storage)) {
    CubeFaces faces;
    for (int f = 0; f < 6; ++f) faces[f] = std::move(map.faces[f]);
    imageOptions.alpha = true;  // the empty cells
    WriteTextureFile(path, SingleImageTexture(PackCubeAtlas(faces, *atlas), options.metadata), imageOptions);
  } else {
    imageOptions.alpha = IsDiscLayout(map.layout);  // alpha 0 outside the disc
    WriteTextureFile(path, SingleImageTexture(std::move(map.faces[0]), options.metadata), imageOptions);
  }
  return {path};
}

}  // namespace probebake
