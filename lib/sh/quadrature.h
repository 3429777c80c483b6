#pragma once
// The weight of each texel when a map is integrated against smooth functions (SH projection).
//
// A texel's exact solid angle Ω_T is the right weight when the texel holds the mean of the map
// over its footprint: a one-texel sun then projects with exactly its energy. But a map is also a
// set of point samples of a smooth function, and for those the midpoint rule Σ f(c_T) Ω_T is off
// by O(h²): 2–4e-6 relative for 16 coefficients from a 256² cube or a 1024×512 lat-long. The
// weights here are the exact solid angles plus the second-order (Euler–Maclaurin) correction of
// that error, which is itself a weight per texel because the error depends only on f times known
// functions of the layout's geometry. The correction is small and smooth, so the weights stay
// within 5e-4 of the solid angles (tests/sh/projection_test.cpp prints the figure), sum to 4π,
// and integrate smooth maps to O(h⁴):
//   - lat-long, h = π/H: the rule over θ errs by −(h²/24)(∫ F sin θ dθ − F(0) − F(π)) for the
//     row integrals F (the columns' midpoint rule is exact for the azimuth), so every row is scaled
//     by 1 + h²/24 and the pole terms are taken from the K rows within 0.1 rad of each pole (at
//     most 16), in proportion to their solid angles (a change of 1/(12K²) there: 3.3e-4 for
//     H ≥ 512, 2% for the two polar rows of a 64-high map).
//   - cube, per face in face coordinates (s, t), h = 2/N, J = (1 + s² + t²)^(−3/2): the error is
//     (h²/24)(∫ f ΔJ − ∮ f ∂J/∂n − ∮ J ∂f/∂n), so each texel gets −(h⁴/24) ΔJ(centre) and each
//     texel on a face edge + (h³/24) ∂J/∂n at its edge midpoint. The ∮ J ∂f/∂n terms of two
//     adjacent faces cancel only at the middle of their edge (elsewhere the faces' coordinate lines
//     meet at an angle), so an O(h²) remainder is left along the edges: 5e-7 relative for a random
//     16-coefficient map from a 256² cube, 2.4e-6 for Y_10 = xyz alone (1.9e-6 and 9.1e-6 with
//     the solid angles alone).
//   - disc and octahedral layouts: the exact solid angle (no cheap correction is known to us).
#include <vector>

#include "probebake/sphere/env_map.h"

namespace probebake {

class QuadratureWeights {
 public:
  QuadratureWeights(Layout layout, int width, int height);
  double At(int face, int i, int j) const {
    switch (kind_) {
      case Kind::PerRow: return values_[j];
      case Kind::PerFaceTexel: return values_[size_t(j) * width_ + i];
      default: return omega_.At(face, i, j);
    }
  }

 private:
  enum class Kind { PerRow, PerFaceTexel, SolidAngle } kind_;
  int width_;
  SolidAngleTable omega_;
  std::vector<double> values_;
};

}  // namespace probebake
