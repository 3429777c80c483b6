#pragma once
// RGBD, the 8-bit HDR packing glTF's EXT_lights_image_based expects in 4-channel PNGs, exactly as
// Babylon.js packs and unpacks it (its rgbdEncode / rgbdDecode shaders):
//   D = clamp(floor(max(255 / max(r, g, b), 1)) / 255, 0, 1),  rgb' = (rgb · D)^(1/2.2),  a = D
//   decode: rgb = rgb'^2.2 / a
// so a texel keeps its own scale: values from ~5e-6 to 255 survive, anything brighter clips to 255.
#include <array>
#include <cstdint>

#include "probebake/image/image.h"

namespace probebake {

// The largest value RGBD holds.
inline constexpr float kRgbdMax = 255.0f;

std::array<uint8_t, 4> EncodeRgbd(float r, float g, float b);
std::array<float, 3> DecodeRgbd(const uint8_t rgbd[4]);

// The image packed, each byte b stored as b / 255 (what an 8-bit writer with no colour
// conversion turns back into b).
Image EncodeRgbdImage(const Image& linear);

}  // namespace probebake
