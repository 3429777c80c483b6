#pragma once
// Projection onto the SH basis: L_i = ∫ L(d) Y_i(d) dω.
#include "probebake/sh/coeffs.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

// A map in any layout, each texel weighted by its exact solid angle (disc texels outside the disc
// skipped), summed in double. Rows are summed in a fixed order, so the result is bit-identical for
// any thread count.
ShCoeffs ProjectEnvMap(const EnvMap& map, int coeffs);

// Weighted direction samples (Monte Carlo, quasi-Monte Carlo): Σ w_k L_k Y_i(d_k). For N uniform
// samples over the sphere the weight is 4π/N.
class ShAccumulator {
 public:
  explicit ShAccumulator(int coeffs) { sum_.count = coeffs; }
  void Add(const Vec3& unitDirection, const ShRgb& radiance, double weight) {
    // A fixed count per call, so the sums unroll (a probe bake adds one sample per ray).
    switch (sum_.count) {
      case 4: return AddFixed<4>(unitDirection, radiance, weight);
      case 9: return AddFixed<9>(unitDirection, radiance, weight);
      case 16: return AddFixed<16>(unitDirection, radiance, weight);
    }
    double y[kMaxShCoeffs];
    EvalShBasis(unitDirection, sum_.count, y);
    for (int i = 0; i < sum_.count; ++i)
      for (int ch = 0; ch < 3; ++ch) sum_.c[i][ch] += weight * radiance[ch] * y[i];
  }
  const ShCoeffs& Sum() const { return sum_; }

 private:
  template <int kCount>
  void AddFixed(const Vec3& unitDirection, const ShRgb& radiance, double weight) {
    double y[kMaxShCoeffs];
    EvalShBasis(unitDirection, kCount, y);
    const double w[3] = {weight * radiance[0], weight * radiance[1], weight * radiance[2]};
    for (int i = 0; i < kCount; ++i)
      for (int ch = 0; ch < 3; ++ch) sum_.c[i][ch] += w[ch] * y[i];
  }

  ShCoeffs sum_;
};

}  // namespace probebake
