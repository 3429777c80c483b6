#include "probebake/image/rgbd.h"

#include <algorithm>
#include <cmath>

namespace probebake {
namespace {

uint8_t Byte(double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

}  // namespace

std::array<uint8_t, 4> EncodeRgbd(float r, float g, float b) {
  // Babylon's maxEps: the largest channel, at least 1e-6 (so black packs with D = 1).
  const double peak = std::max({double(r), double(g), double(b), 1e-6});
  const double d = std::clamp(std::floor(std::max(kRgbdMax / peak, 1.0)) / 255.0, 0.0, 1.0);
  // The alpha byte is D exactly (floor(...) is an integer 1…255); the colour is scaled by the
  // D that byte decodes to, so that decoding divides by the same number.
  const uint8_t a = Byte(d);
  const double scale = a / 255.0;
  auto encode = [&](float v) { return Byte(std::pow(std::max(0.0, double(v)) * scale, 1.0 / 2.2)); };
  return {encode(r), encode(g), encode(b), a};
}

std::array<float, 3> DecodeRgbd(const uint8_t rgbd[4]) {
  const double d = std::max<int>(rgbd[3], 1) / 255.0;
  auto decode = [&](uint8_t v) { return float(std::pow(v / 255.0, 2.2) / d); };
  return {decode(rgbd[0]), decode(rgbd[1]), decode(rgbd[2])};
}

Image EncodeRgbdImage(const Image& linear) {
  Image out(linear.Width(), linear.Height());
  for (size_t t = 0; t < linear.TexelCount(); ++t) {
    const float* in = linear.Data() + 4 * t;
    const std::array<uint8_t, 4> packed = EncodeRgbd(in[0], in[1], in[2]);
    for (int c = 0; c < 4; ++c) out.Data()[4 * t + c] = packed[c] / 255.0f;
  }
  return out;
}

}  // namespace probebake
