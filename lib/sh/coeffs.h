#pragma once
// A set of RGB spherical-harmonic coefficients, c[i][channel] for i in CONVENTIONS.md order.
#include <array>

#include "probebake/core/math.h"
#include "probebake/sh/basis.h"

namespace probebake {

using ShRgb = std::array<double, 3>;

struct ShCoeffs {
  int count = 9;  // 4, 9 or 16
  std::array<ShRgb, kMaxShCoeffs> c{};
};

// Σ c_i Y_i(d) per channel.
inline ShRgb EvaluateSh(const ShCoeffs& sh, const Vec3& d) {
  double y[kMaxShCoeffs];
  EvalShBasis(d, sh.count, y);
  ShRgb v{0, 0, 0};
  for (int i = 0; i < sh.count; ++i)
    for (int ch = 0; ch < 3; ++ch) v[ch] += sh.c[i][ch] * y[i];
  return v;
}

// Multiplies band l by factor[l] (windows, the cosine kernel).
inline ShCoeffs ScaleBands(ShCoeffs sh, const double* factor) {
  for (int i = 0; i < sh.count; ++i)
    for (double& v : sh.c[i]) v *= factor[ShBandOf(i)];
  return sh;
}

// Radiance coefficients → irradiance coefficients, E(n) = Σ Â_l L_i Y_i(n).
inline ShCoeffs RadianceToIrradiance(const ShCoeffs& radiance) {
  double a[4];
  for (int l = 0; l < 4; ++l) a[l] = CosineLobeBand(l);
  return ScaleBands(radiance, a);
}

}  // namespace probebake
