#pragma once
// A material texture of a scene, decoded to linear RGBA floats, sampled bilinearly with glTF's
// default repeat wrap.
#include <vector>

#include "core/math.h"

namespace probebake {

struct MaterialTexture {
  int width = 0, height = 0;
  std::vector<float> rgba;  // linear; row 0 is the top (glTF UV (0, 0) is the top-left corner)

  // Bilinear, wrapping, at glTF UV coordinates.
  void Sample(const Vec2& uv, float out[4]) const;
};

// The sRGB transfer function, sRGB-encoded [0, 1] to linear.
float SrgbToLinear(float v);

}  // namespace probebake
