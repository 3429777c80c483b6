// The fast SH polynomials against the associated-Legendre reference, orthonormality by quadrature,
// and the cosine-lobe kernel.
#include <gtest/gtest.h>

#include <random>

#include "probebake/sh/basis.h"
#include "sh_test_support.h"
#include "test_support.h"

namespace probebake {
namespace {

TEST(ShBasis, PolynomialsEqualLegendreReference) {
  std::mt19937 rng(7);
  for (int k = 0; k < 500; ++k) {
    const Vec3 d = testing::RandomUnitVector(rng);
    double y[kMaxShCoeffs];
    EvalShBasis(d, 16, y);
    for (int l = 0; l <= 3; ++l)
      for (int m = -l; m <= l; ++m) EXPECT_NEAR(y[l * (l + 1) + m], ShBasisReference(l, m, d), 1e-12) << l << " " << m << " " << d;
  }
}

TEST(ShBasis, TableOfConventions) {
  // The rounded table of CONVENTIONS.md, entry by entry, at a direction with no zero component.
  const Vec3 d = glm::normalize(Vec3{0.3, -0.5, 0.8});
  const double x = d.x, y = d.y, z = d.z;
  const double table[16] = {0.282095,
                            0.488603 * y,
                            0.488603 * z,
                            0.488603 * x,
                            1.092548 * x * y,
                            1.092548 * y * z,
                            0.315392 * (3 * z * z - 1),
                            1.092548 * x * z,
                            0.546274 * (x * x - y * y),
                            0.590044 * y * (3 * x * x - y * y),
                            2.890611 * x * y * z,
                            0.457046 * y * (5 * z * z - 1),
                            0.373176 * z * (5 * z * z - 3),
                            0.457046 * x * (5 * z * z - 1),
                            1.445306 * z * (x * x - y * y),
                            0.590044 * x * (x * x - 3 * y * y)};
  double v[16];
  EvalShBasis(d, 16, v);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(v[i], table[i], 2e-6) << i;
}

TEST(ShBasis, ReferenceIsOrthonormalToBandSix) {
  // Gauss–Legendre in cos θ times a uniform rule in φ integrates products of bands ≤ 6 exactly.
  const int L = 6;
  const auto rule = SphereProductRule(2 * L);
  const int n = (L + 1) * (L + 1);
  std::vector<std::vector<double>> values(rule.size(), std::vector<double>(n));
  for (size_t q = 0; q < rule.size(); ++q)
    for (int l = 0; l <= L; ++l)
      for (int m = -l; m <= l; ++m) values[q][l * (l + 1) + m] = ShBasisReference(l, m, rule[q].direction);
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      double s = 0;
      for (size_t q = 0; q < rule.size(); ++q) s += rule[q].weight * values[q][a] * values[q][b];
      EXPECT_NEAR(s, a == b ? 1.0 : 0.0, 1e-12) << a << " " << b;
    }
}

TEST(ShBasis, CosineLobeBandsAreTheClampedCosineProjection) {
  // Funk–Hecke: Â_l = 2π ∫_0^1 t P_l(t) dt, integrated here by Gauss–Legendre on [0, 1].
  for (int l = 0; l <= 6; ++l) {
    double s = 0;
    for (const auto& [t, w] : GaussLegendre(16, 0.0, 1.0)) s += w * t * LegendreP(l, t);
    EXPECT_NEAR(CosineLobeBand(l), kTwoPi * s, 1e-13) << l;
  }
  EXPECT_DOUBLE_EQ(CosineLobeBand(0), kPi);
  EXPECT_DOUBLE_EQ(CosineLobeBand(1), 2 * kPi / 3);
  EXPECT_DOUBLE_EQ(CosineLobeBand(2), kPi / 4);
  EXPECT_EQ(CosineLobeBand(3), 0.0);
}

}  // namespace
}  // namespace probebake
