#include "probebake/formats/dds.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "probebake/core/error.h"
#include "probebake/formats/byte_io.h"
#include "probebake/formats/input_limits.h"

namespace probebake {
namespace {

// DDS_HEADER flags, caps and the DX10 header fields (Microsoft's DDS reference, DirectXTex DDS.h).
constexpr uint32_t kMagic = 0x20534444;  // "DDS "
constexpr uint32_t kDdsdCaps = 0x1, kDdsdHeight = 0x2, kDdsdWidth = 0x4, kDdsdPitch = 0x8;
constexpr uint32_t kDdsdPixelFormat = 0x1000, kDdsdMipMapCount = 0x20000;
constexpr uint32_t kDdpfFourCC = 0x4, kDdpfRgb = 0x40;
constexpr uint32_t kFourCCDx10 = 0x30315844;  // "DX10"
constexpr uint32_t kCapsComplex = 0x8, kCapsTexture = 0x1000, kCapsMipMap = 0x400000;
constexpr uint32_t kCaps2Cubemap = 0x200, kCaps2AllFaces = 0xFC00;
constexpr uint32_t kDimensionTexture2D = 3, kMiscTextureCube = 0x4;
constexpr uint32_t kLegacyRgba16f = 113, kLegacyRgba32f = 116;  // D3DFMT_A16B16G16R16F / A32B32G32R32F

int LevelSize(int size, int level) { return std::max(1, size >> level); }

}  // namespace

void WriteDds(const std::string& path, const Texture& tex) {
  const PixelFormatInfo& info = Info(tex.format);
  const uint32_t levels = uint32_t(tex.LevelCount());
  const bool cube = tex.faceCount == 6;
  ByteWriter out(path);
  out.U32(kMagic);
  out.U32(124);  // dwSize
  out.U32(kDdsdCaps | kDdsdHeight | kDdsdWidth | kDdsdPitch | kDdsdPixelFormat | (levels > 1 ? kDdsdMipMapCount : 0));
  out.U32(uint32_t(tex.height));
  out.U32(uint32_t(tex.width));
  out.U32(uint32_t(tex.width) * info.texelBytes);  // pitch of level 0
  out.U32(0);                                      // depth
  out.U32(levels);
  for (int i = 0; i < 11; ++i) out.U32(0);  // dwReserved1
  // DDS_PIXELFORMAT: FourCC "DX10", the real format is in the extended header.
  out.U32(32);
  out.U32(kDdpfFourCC);
  out.U32(kFourCCDx10);
  for (int i = 0; i < 5; ++i) out.U32(0);
  out.U32(kCapsTexture | ((cube || levels > 1) ? kCapsComplex : 0) | (levels > 1 ? kCapsMipMap : 0));
  out.U32(cube ? kCaps2Cubemap | kCaps2AllFaces : 0);
  out.U32(0);
  out.U32(0);
  out.U32(0);  // dwReserved2
  // DDS_HEADER_DXT10
  out.U32(info.dxgiFormat);
  out.U32(kDimensionTexture2D);
  out.U32(cube ? kMiscTextureCube : 0);
  out.U32(1);  // arraySize: one texture (one cube), not six
  out.U32(0);  // miscFlags2: alpha mode unknown
  for (int f = 0; f < tex.faceCount; ++f)
    for (uint32_t l = 0; l < levels; ++l) {
      const Image& face = tex.levels[l][f];
      PROBEBAKE_CHECK(face.Width() == LevelSize(tex.width, int(l)) && face.Height() == LevelSize(tex.height, int(l)),
                      "DDS '" + path + "': level " + std::to_string(l) + " has the wrong size");
      AppendEncoded(out, tex.format, face);
    }
  out.Finish();
}

bool LooksLikeDds(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint32_t magic = 0;
  return in.read(reinterpret_cast<char*>(&magic), 4) && magic == kMagic;
}

// The headers are read first and the texels straight into their images (float texels copied by the
// read itself): a whole-file buffer of a multi-megabyte texture cost more to fault in and copy than
// the conversion that reads it.
Texture ReadDds(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  const uint64_t fileBytes = uint64_t(std::max<std::streamoff>(0, file.tellg()));
  std::vector<uint8_t> bytes(size_t(std::min<uint64_t>(fileBytes, 148)));  // the header and the DX10 header, as far as they go
  file.seekg(0);
  if (!bytes.empty() && !file.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
    throw Error("cannot read '" + path + "': read failed");
  ByteReader in(bytes, path);
  in.Require(128, "the DDS header");
  if (in.U32() != kMagic) throw Error("cannot read '" + path + "': not a DDS file");
  if (in.U32() != 124) throw Error("cannot read '" + path + "': DDS header size is not 124");
  const uint32_t flags = in.U32(), height = in.U32(), width = in.U32();
  in.U32();  // pitch
  const uint32_t depth = in.U32(), mipCount = in.U32();
  in.Seek(76 + 4);
  const uint32_t pfFlags = in.U32(), fourCC = in.U32(), rgbBits = in.U32(), rMask = in.U32(), gMask = in.U32(), bMask = in.U32();
  in.Seek(112);
  const uint32_t caps2 = in.U32();
  std::optional<PixelFormat> format;
  // DDSCAPS2_CUBEMAP with fewer than all six face bits is a partial cube (D3D9 allowed it); the
  // faces present are stored in order, so reading it as a full cube would misplace them.
  const bool capsCube = (caps2 & kCaps2Cubemap) != 0;
  if (capsCube && (caps2 & kCaps2AllFaces) != kCaps2AllFaces) {
    char faceBits[12];
    std::snprintf(faceBits, sizeof faceBits, "0x%04x", caps2 & kCaps2AllFaces);
    throw Error("cannot read '" + path + "': a partial cube map (DDSCAPS2 face bits " + faceBits + ", not all six faces) is not an environment map");
  }
  bool cube = capsCube;
  uint32_t arraySize = 1;
  uint64_t dataStart = 128;
  std::string what;
  if ((pfFlags & kDdpfFourCC) && fourCC == kFourCCDx10) {
    in.Require(20, "the DX10 header");
    in.Seek(128);
    const uint32_t dxgi = in.U32(), dimension = in.U32(), misc = in.U32();
    arraySize = in.U32();
    dataStart = 148;
    format = PixelFormatFromDxgi(dxgi);
    what = "DXGI format " + std::to_string(dxgi);
    if (dimension != kDimensionTexture2D) throw Error("cannot read '" + path + "': only 2D and cube DDS textures are environment maps");
    cube = cube || (misc & kMiscTextureCube);
  } else if (pfFlags & kDdpfFourCC) {
    // Legacy float FourCCs hold RGBA in the same byte order as the DXGI formats.
    if (fourCC == kLegacyRgba16f) format = PixelFormat::Rgba16f;
    if (fourCC == kLegacyRgba32f) format = PixelFormat::Rgba32f;
    what = "FourCC " + std::to_string(fourCC);
  } else if ((pfFlags & kDdpfRgb) && rgbBits == 32 && rMask == 0xff && gMask == 0xff00 && bMask == 0xff0000) {
    format = PixelFormat::Rgba8Srgb;  // legacy A8B8G8R8: treated as sRGB colour, as image editors write it
    what = "A8B8G8R8";
  } else {
    what = "legacy pixel format";
  }
  if (!format)
    throw Error("cannot read '" + path + "': DDS " + what + " is not supported (supported: " + PixelFormatNames() +
                "; block-compressed DDS is not read)");
  if (arraySize != 1) throw Error("cannot read '" + path + "': DDS texture arrays are not environment maps");
  if ((flags & 0x800000) && depth > 1) throw Error("cannot read '" + path + "': 3D DDS textures are not environment maps");
  if (width == 0 || height == 0) throw Error("cannot read '" + path + "': DDS texture has zero size");
  if (cube && width != height)
    throw Error("cannot read '" + path + "': a cube's faces must be square, this one's are " + std::to_string(width) + "x" + std::to_string(height));
  const int faces = cube ? 6 : 1;
  CheckPixelCount(path, width, height, faces);  // level 0 alone first: this also bounds the sides
  uint32_t maxLevels = 1;                       // levels until the larger side reaches 1
  while ((std::max(width, height) >> maxLevels) >= 1) ++maxLevels;
  const uint32_t levels = (flags & kDdsdMipMapCount) ? std::max(1u, mipCount) : 1u;
  if (levels > maxLevels)
    throw Error("cannot read '" + path + "': mipMapCount " + std::to_string(levels) + " is more than a " + std::to_string(width) + "x" +
                std::to_string(height) + " image has (" + std::to_string(maxLevels) + ")");
  const uint32_t texelBytes = Info(*format).texelBytes;
  uint64_t texels = 0;
  for (uint32_t l = 0; l < levels; ++l) texels += uint64_t(LevelSize(int(width), int(l))) * LevelSize(int(height), int(l)) * faces;
  CheckTexelTotal(path, texels,
                  "the " + std::to_string(width) + "x" + std::to_string(height) + " texture (" + std::to_string(faces) + " faces, " +
                      std::to_string(levels) + " levels)");
  const uint64_t need = texels * texelBytes;
  if (fileBytes < dataStart || fileBytes - dataStart < need)
    throw Error("cannot read '" + path + "': file is truncated (needs " + std::to_string(dataStart + need) + " bytes, has " +
                std::to_string(fileBytes) + ")");
  Texture tex;
  tex.format = *format;
  tex.width = int(width);
  tex.height = int(height);
  tex.faceCount = faces;
  tex.levels.assign(levels, std::vector<Image>(faces));
  file.seekg(std::streamoff(dataStart));
  auto readInto = [&](void* to, size_t n) {
    if (!file.read(static_cast<char*>(to), std::streamsize(n))) throw Error("cannot read '" + path + "': read failed");
  };
  std::vector<uint8_t> row;
  for (int f = 0; f < faces; ++f)
    for (uint32_t l = 0; l < levels; ++l) {
      Image image(LevelSize(int(width), int(l)), LevelSize(int(height), int(l)));
      if (*format == PixelFormat::Rgba32f) {
        readInto(image.Data(), image.TexelCount() * texelBytes);  // the stored bytes are the image's floats
      } else {
        row.resize(size_t(image.Width()) * texelBytes);
        for (int y = 0; y < image.Height(); ++y) {
          readInto(row.data(), row.size());
          DecodeTexels(*format, row.data(), size_t(image.Width()), image.Texel(0, y));
        }
      }
      tex.levels[l][f] = std::move(image);
    }
  return tex;
}

}  // namespace probebake
