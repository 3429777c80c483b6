#pragma once
// A GPU texture as KTX2 and DDS store it: a pixel format, one or six faces, a mip chain, and
// string metadata. Level 0 is the largest; level k is max(1, size >> k) on a side.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "probebake/image/image.h"

namespace probebake {

// Rg16f and Rg32f hold two channels (the DFG table); they decode with B = 0 and A = 1.
enum class PixelFormat : uint8_t { Rgba16f, Rgba32f, B10g11r11, E5b9g9r9, Rgba8Srgb, Rg16f, Rg32f };

struct PixelFormatInfo {
  PixelFormat format;
  const char* name;     // the CLI spelling: "rgba16f", ...
  uint32_t vkFormat;    // Vulkan / KTX2
  uint32_t dxgiFormat;  // DXGI / DDS DX10
  uint32_t texelBytes;
  uint32_t typeSize;  // KTX2 typeSize
};

const PixelFormatInfo& Info(PixelFormat format);
std::optional<PixelFormat> ParsePixelFormat(const std::string& name);
std::optional<PixelFormat> PixelFormatFromVk(uint32_t vkFormat);
std::optional<PixelFormat> PixelFormatFromDxgi(uint32_t dxgiFormat);
std::string PixelFormatNames();  // "rgba16f, rgba32f, ..." for messages

struct Texture {
  PixelFormat format = PixelFormat::Rgba16f;
  int width = 0, height = 0;
  int faceCount = 1;                       // 1 or 6
  int depth = 0;                           // 0: 2D or cube; > 0: a 3D texture (KTX2 only, one level)
  std::vector<std::vector<Image>> levels;  // [level][face], or [0][z slice] for a 3D texture
  std::map<std::string, std::string> metadata;

  int LevelCount() const { return int(levels.size()); }
};

// Encodes `count` linear RGBA texels into the format's bytes, and back.
void EncodeTexels(PixelFormat format, const float* rgba, size_t count, uint8_t* out);
void DecodeTexels(PixelFormat format, const uint8_t* in, size_t count, float* rgba);

class ByteWriter;
// Encodes an image row by row onto `out`.
void AppendEncoded(ByteWriter& out, PixelFormat format, const Image& image);

}  // namespace probebake
