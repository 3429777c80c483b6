#pragma once
// Quadrature and analytic maps for the SH tests.
#include <random>
#include <utility>
#include <vector>

#include "probebake/core/gauss_legendre.h"
#include "probebake/sh/coeffs.h"
#include "probebake/sphere/env_map.h"

namespace probebake::testing {

Vec3 RandomUnitVector(std::mt19937& rng);

// Random coefficients of the given count (each channel in [−1, 1], L_0 larger).
ShCoeffs RandomCoefficients(int count, std::mt19937& rng);
// A map whose texels hold f(d) at their centres.
template <typename F>
EnvMap MapOf(Layout layout, int w, int h, F f) {
  EnvMap m = MakeEnvMap(layout, w, h);
  for (int face = 0; face < m.FaceCount(); ++face)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const ShRgb v = f(TexelPointToDirection(layout, w, h, {face, i + 0.5, j + 0.5}));
        float* t = m.faces[face].Texel(i, j);
        for (int c = 0; c < 3; ++c) t[c] = float(v[c]);
      }
  return m;
}

}  // namespace probebake::testing
