#include "scene/material_texture.h"

#include <cmath>

namespace probebake {

float SrgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

void MaterialTexture::Sample(const Vec2& uv, float out[4]) const {
  const double x = uv.x * width - 0.5, y = uv.y * height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const float ax = float(x - fx), ay = float(y - fy);
  auto wrap = [](long v, int n) { return int(((v % n) + n) % n); };
  const int x0 = wrap(long(fx), width), x1 = wrap(long(fx) + 1, width);
  const int y0 = wrap(long(fy), height), y1 = wrap(long(fy) + 1, height);
  const float* a = &rgba[(size_t(y0) * width + x0) * 4];
  const float* b = &rgba[(size_t(y0) * width + x1) * 4];
  const float* c = &rgba[(size_t(y1) * width + x0) * 4];
  const float* d = &rgba[(size_t(y1) * width + x1) * 4];
  for (int k = 0; k < 4; ++k) {
    const float top = a[k] + ax * (b[k] - a[k]), bottom = c[k] + ax * (d[k] - c[k]);
    out[k] = top + ay * (bottom - top);
  }
}

}  // namespace probebake
