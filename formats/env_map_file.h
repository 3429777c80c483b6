#pragma once
// Environment maps in files: which layout a file holds, and how a map is stored.
//
// Recognition (CONVENTIONS.md layouts): KTX2 / DDS with six faces = cube; a 2:1 image = lat-long;
// 4:3 / 3:4 = hcross / vcross; 6:1 / 1:6 = hstrip / vstrip; NAME_px.EXT (or NAME.EXT with
// NAME_px.EXT beside it) = six face files; a square image is a mirror ball, an angular map or an
// octahedral map and needs `from` to say which.
#include <optional>
#include <string>
#include <vector>

#include "probebake/formats/image_file.h"
#include "probebake/formats/texture.h"
#include "probebake/image/sanitize.h"
#include "probebake/sphere/cube_atlas.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

// How a map is laid out in its file(s).
enum class EnvStorage : uint8_t {
  LatLong,
  MirrorBall,
  Angular,
  Octahedral,  // one 2-D image
  Cube,        // a KTX2 / DDS cube texture
  HCross,
  VCross,
  HStrip,
  VStrip,  // one atlas image
  Faces,   // six files NAME_px.EXT … NAME_nz.EXT
};

const char* EnvStorageName(EnvStorage storage);
std::optional<EnvStorage> ParseEnvStorage(const std::string& name);
std::string EnvStorageNames();  // for messages and --help
Layout StorageLayout(EnvStorage storage);
bool IsAtlas(EnvStorage storage);  // hcross, vcross, hstrip, vstrip
// What an output file holds when the user names no layout (`to`): the extension decides, a cube
// for .ktx2 and .dds, a lat-long otherwise.
EnvStorage OutputStorage(ImageFormat format, std::optional<EnvStorage> to);

struct EnvReadOptions {
  std::optional<EnvStorage> from;
  std::string colorspace;
  // For `info`: a square image without `from` is returned unrecognised instead of refused.
  bool allowUnrecognised = false;
};

struct LoadedEnvMap {
  EnvMap map;
  EnvStorage storage = EnvStorage::LatLong;
  bool recognised = true;  // false only with allowUnrecognised
  ImageFileInfo info;
  std::vector<std::string> files;     // what was read (six for faces)
  std::vector<std::string> warnings;  // doubtful but usable input
};

LoadedEnvMap ReadEnvMap(const std::string& path, const EnvReadOptions& options = {});

struct EnvWriteOptions {
  EnvStorage storage = EnvStorage::LatLong;
  PixelFormat textureFormat = PixelFormat::Rgba16f;  // KTX2 / DDS
  ExrPixelType exrPixelType = ExrPixelType::Half;
  std::string colorspace;  // 8-bit outputs
  int mipLevels = 1;       // KTX2 / DDS: 1 = level 0 only, 0 = full chain
  std::map<std::string, std::string> metadata;
};

// The six face file names of a `faces` output or input: NAME_px.EXT … NAME_nz.EXT.
std::vector<std::string> FaceFileNames(const std::string& path);

// Writes through temporaries renamed into place only when every file is complete.
// Returns the paths written.
std::vector<std::string> WriteEnvMap(const std::string& path, EnvMap map, const EnvWriteOptions& options);

}  // namespace probebake
