#pragma once
// The weight of each texel when a map is integrated against smooth functions (SH projection).
//
// A texel's exact solid angle Ω_T is the right weight for a texel that holds the mean of the map
// over its footprint, but a map is also a set of point samples of a smooth function, and then the
// midpoint rule Σ f(c_T) Ω_T is off by O(h²): 2–4e-6 relative for 16 coefficients from a 256² cube
// or a 1024×512 lat-long, measured. So for the two layouts with a regular grid the weights are a
// quadrature rule exact for smooth maps (to rounding for band-limited ones, tests/sh), which sums
// to 4π like the solid angles and differs from each texel's solid angle by O(h²) (the test prints
// the largest difference):
//   - lat-long: each row's weight is Fejér's first rule in cos θ (its nodes are exactly the row
//     centres θ_j = π(j + ½)/H), exact for polynomials in cos θ of degree < H, and the columns are
//     the periodic midpoint rule, exact for every band below W/2.
//   - cube: the midpoint rule on each face in pixel coordinates, h²·J(centre), with the
//     Euler–Maclaurin end correction on the two outermost texels of each row and column
//     (×(1 ± 1/24)), renormalised to sum to 4π.
//   - disc and octahedral layouts: the exact solid angle (their texel grids do not follow the
//     sphere's coordinates, and no cheap exact rule is known to us).
#include <vector>

#include "sphere/env_map.h"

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
