#include "probebake/scene/material_texture.h"

#include <algorithm>
#include <cmath>

namespace probebake {
namespace {

// The texel a (possibly out-of-range) index `v` of an `n`-texel axis reads.
int WrapIndex(long v, int n, TextureWrap mode) {
  switch (mode) {
    case TextureWrap::ClampToEdge: return int(std::clamp<long>(v, 0, n - 1));
    case TextureWrap::MirroredRepeat: {
      const long period = 2L * n, m = ((v % period) + period) % period;
      return int(m < n ? m : period - 1 - m);
    }
    case TextureWrap::Repeat: break;
  }
  return int(((v % n) + n) % n);
}

// SrgbToLinear of every byte value, for the 8-bit textures.
struct SrgbTable {
  float linear[256];
  SrgbTable() {
    for (int k = 0; k < 256; ++k) linear[k] = SrgbToLinear(float(k / 255.0));
  }
};

}  // namespace

float SrgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

void MaterialTexture::Sample(const Vec2& uv, float out[4], TextureWrap s, TextureWrap t) const {
  // Far outside [0, 1] (a huge texture-transform scale) the index would overflow a long.
  const double x = std::clamp(uv.x, -1e12, 1e12) * width - 0.5, y = std::clamp(uv.y, -1e12, 1e12) * height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const float ax = float(x - fx), ay = float(y - fy);
  const int x0 = WrapIndex(long(fx), width, s), x1 = WrapIndex(long(fx) + 1, width, s);
  const int y0 = WrapIndex(long(fy), height, t), y1 = WrapIndex(long(fy) + 1, height, t);
  const size_t at[4] = {(size_t(y0) * width + x0) * 4, (size_t(y0) * width + x1) * 4, (size_t(y1) * width + x0) * 4, (size_t(y1) * width + x1) * 4};
  float texel[4][4];
  const float *a = texel[0], *b = texel[1], *c = texel[2], *d = texel[3];
  if (!srgb8.empty()) {
    static const SrgbTable table;
    for (int n = 0; n < 4; ++n) {
      for (int k = 0; k < 3; ++k) texel[n][k] = table.linear[srgb8[at[n] + k]];
      texel[n][3] = float(srgb8[at[n] + 3] / 255.0);
    }
  } else {
    a = &rgba[at[0]], b = &rgba[at[1]], c = &rgba[at[2]], d = &rgba[at[3]];
  }
  for (int k = 0; k < 4; ++k) {
    const float top = a[k] + ax * (b[k] - a[k]), bottom = c[k] + ax * (d[k] - c[k]);
    out[k] = top + ay * (bottom - top);
  }
}

void TextureLookup::SetTransform(const Vec2& offsetUv, double rotation, const Vec2& scale) {
  // R = [cos sin; −sin cos] in rows; glm matrices are column-major.
  const double c = std::cos(rotation), s = std::sin(rotation);
  const glm::dmat2 r(c, -s, s, c);
  const glm::dmat2 sc(scale.x, 0, 0, scale.y);
  linear = r * sc;
  offset = offsetUv;
}

}  // namespace probebake
