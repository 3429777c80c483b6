// Projection of maps with closed-form coefficients, in several layouts.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <tbb/global_control.h>

#include "probebake/sh/projection.h"
#include "probebake/sh/quadrature.h"
#include "sh_test_support.h"

namespace probebake {
namespace {

double MaxRelativeError(const ShCoeffs& got, const ShCoeffs& want) {
  double scale = 0, err = 0;
  for (int i = 0; i < want.count; ++i)
    for (int c = 0; c < 3; ++c) {
      scale = std::max(scale, std::abs(want.c[i][c]));
      err = std::max(err, std::abs(got.c[i][c] - want.c[i][c]));
    }
  return err / scale;
}

struct ProjectionShape {
  Layout layout;
  int w, h;
};
const ProjectionShape kProjectionShapes[] = {{Layout::Cube, 256, 256}, {Layout::LatLong, 1024, 512}};
const ProjectionShape kAllShapes[] = {{Layout::Cube, 256, 256},
                                      {Layout::LatLong, 1024, 512},
                                      {Layout::MirrorBall, 512, 512},
                                      {Layout::Angular, 512, 512},
                                      {Layout::Octahedral, 512, 512}};

TEST(ShProjection, QuadratureWeightsSumTo4PiAndStayCloseToTheSolidAngles) {
  for (const ProjectionShape& s : kAllShapes) {
    const QuadratureWeights q(s.layout, s.w, s.h);
    const SolidAngleTable omega(s.layout, s.w, s.h);
    double sum = 0, worst = 0;
    const int faces = s.layout == Layout::Cube ? 6 : 1;
    for (int f = 0; f < faces; ++f)
      for (int j = 0; j < s.h; ++j)
        for (int i = 0; i < s.w; ++i) {
          sum += q.At(f, i, j);
          if (omega.At(f, i, j) > 0) worst = std::max(worst, std::abs(q.At(f, i, j) / omega.At(f, i, j) - 1));
        }
    std::printf("[figure] quadrature weights of %s %dx%d: largest relative difference from the texel solid angle %.2e\n", LayoutName(s.layout), s.w,
                s.h, worst);
    EXPECT_NEAR(sum, kFourPi, 1e-10) << LayoutName(s.layout);
    EXPECT_LT(worst, 1e-3) << LayoutName(s.layout);  // cube corners: two edge terms
  }
}

TEST(ShProjection, BandLimitedMapGivesItsCoefficients) {
  std::mt19937 rng(3);
  for (int count : {4, 9, 16}) {
    const ShCoeffs want = testing::RandomCoefficients(count, rng);
    for (const ProjectionShape& s : kProjectionShapes) {
      const EnvMap map = testing::MapOf(s.layout, s.w, s.h, [&](const Vec3& d) { return EvaluateSh(want, d); });
      const ShCoeffs got = ProjectEnvMap(map, count);
      const double e = MaxRelativeError(got, want);
      std::printf("[figure] band-limited %d coefficients from %s %dx%d: max relative error %.2e\n", count, LayoutName(s.layout), s.w, s.h, e);
      EXPECT_LT(e, 1e-6) << count << " " << LayoutName(s.layout);
    }
  }
}

ShCoeffs Zero(int count) {
  ShCoeffs z;
  z.count = count;
  return z;
}

TEST(ShProjection, ConstantGivesTwoRootPiTimesItself) {
  // L_0 = ∫ c Y_0 dω = 4π c / (2√π) = 2√π c; every other coefficient vanishes. Every layout: the
  // weights sum to 4π. The disc and octahedral layouts use the midpoint rule (quadrature.h), whose
  // O(h²) error is largest at the mirror ball's rim, where a texel spans a wide ring about −Z.
  for (const ProjectionShape& s : kAllShapes) {
    const EnvMap map = testing::MapOf(s.layout, s.w, s.h, [](const Vec3&) { return ShRgb{1.5, 0.25, 3.0}; });
    const ShCoeffs got = ProjectEnvMap(map, 16);
    ShCoeffs want = Zero(16);
    want.c[0] = {2 * std::sqrt(kPi) * 1.5, 2 * std::sqrt(kPi) * 0.25, 2 * std::sqrt(kPi) * 3.0};
    const double e = MaxRelativeError(got, want);
    std::printf("[figure] constant from %s: max relative error %.2e\n", LayoutName(s.layout), e);
    EXPECT_LT(e, IsDiscLayout(s.layout) ? 5e-5 : s.layout == Layout::Cube || s.layout == Layout::LatLong ? 1e-7 : 1e-5) << LayoutName(s.layout);
  }
}

TEST(ShProjection, EachBasisFunctionGivesItsOwnCoefficient) {
  double worst[2] = {0, 0};
  for (const ProjectionShape& s : kProjectionShapes)
    for (int i = 0; i < 16; ++i) {
      const EnvMap map = testing::MapOf(s.layout, s.w, s.h, [i](const Vec3& d) {
        double y[kMaxShCoeffs];
        EvalShBasis(d, 16, y);
        return ShRgb{y[i], -y[i], 2 * y[i]};
      });
      ShCoeffs want = Zero(16);
      want.c[i] = {1, -1, 2};
      // The cube's correction (quadrature.h) leaves an O(h²) term along the face edges where the
      // faces' coordinate lines meet at an angle: worst for Y_10 = xyz, which peaks at the corners.
      const double e = MaxRelativeError(ProjectEnvMap(map, 16), want);
      worst[s.layout == Layout::Cube] = std::max(worst[s.layout == Layout::Cube], e);
      EXPECT_LT(e, s.layout == Layout::Cube ? 3e-6 : 1e-6) << LayoutName(s.layout) << " Y_" << i;
    }
  std::printf("[figure] each basis function Y_0..Y_15 alone: worst max relative error latlong 1024x512 %.2e, cube 256x256 %.2e\n", worst[0],
              worst[1]);
}

TEST(ShProjection, LinearGradient) {
  // L(d) = a + b·d: L_0 = 2√π a, and ∫ (b·d) K₁ d_y dω = (4π/3) K₁ b_y, likewise z and x; bands ≥ 2 vanish.
  const double a = 2.0;
  const Vec3 b{0.3, -0.7, 0.5};
  const double k1 = std::sqrt(3.0 / (4.0 * kPi)), f = 4.0 * kPi / 3.0 * k1;
  ShCoeffs want = Zero(9);
  want.c[0] = {2 * std::sqrt(kPi) * a, 2 * std::sqrt(kPi) * a, 2 * std::sqrt(kPi) * a};
  want.c[1] = {f * b.y, f * b.y, f * b.y};
  want.c[2] = {f * b.z, f * b.z, f * b.z};
  want.c[3] = {f * b.x, f * b.x, f * b.x};
  for (const ProjectionShape& s : kProjectionShapes) {
    const EnvMap map = testing::MapOf(s.layout, s.w, s.h, [&](const Vec3& d) {
      const double v = a + glm::dot(b, d);
      return ShRgb{v, v, v};
    });
    EXPECT_LT(MaxRelativeError(ProjectEnvMap(map, 9), want), 1e-6) << LayoutName(s.layout);
  }
}

// A map of the footprint means of f over each texel, by n×n sub-samples weighted by the Jacobian:
// for maps with a kink or an edge, whose point samples alias.
template <typename F>
EnvMap FootprintMap(Layout layout, int w, int h, int n, F f) {
  EnvMap m = MakeEnvMap(layout, w, h);
  for (int face = 0; face < m.FaceCount(); ++face)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        double sum = 0, weight = 0;
        for (int b = 0; b < n; ++b)
          for (int a = 0; a < n; ++a) {
            const TexelPoint p{face, i + (a + 0.5) / n, j + (b + 0.5) / n};
            const double jw = TexelJacobian(layout, w, h, p);
            sum += jw * f(TexelPointToDirection(layout, w, h, p));
            weight += jw;
          }
        float* t = m.faces[face].Texel(i, j);
        t[0] = t[1] = t[2] = float(sum / weight);
      }
  return m;
}

TEST(ShProjection, ClampedCosineLobe) {
  // Funk–Hecke: ∫ max(0, n·d) Y_i(d) dω = Â_l Y_i(n); Â_3 = 0, so band 3 vanishes. The lobe has
  // a kink on the great circle n·d = 0, which 4×4 sub-samples per texel resolve to ~1e-6.
  const Vec3 n = glm::normalize(Vec3{0.4, 0.8, -0.45});
  double y[kMaxShCoeffs];
  EvalShBasis(n, 16, y);
  ShCoeffs want = Zero(16);
  for (int i = 0; i < 16; ++i) want.c[i][0] = want.c[i][1] = want.c[i][2] = CosineLobeBand(ShBandOf(i)) * y[i];
  for (const ProjectionShape& s : kProjectionShapes) {
    const EnvMap map = FootprintMap(s.layout, s.w, s.h, 4, [&](const Vec3& d) { return std::max(0.0, glm::dot(n, d)); });
    const double e = MaxRelativeError(ProjectEnvMap(map, 16), want);
    std::printf("[figure] clamped cosine lobe from %s: max relative error %.2e\n", LayoutName(s.layout), e);
    EXPECT_LT(e, 2e-5) << LayoutName(s.layout);
  }
}

TEST(ShProjection, DiscLightOfKnownRadius) {
  // A disc of radiance 1 and angular radius α about n: Funk–Hecke gives
  // L_i = 2π Y_i(n) ∫_{cos α}^1 P_l(t) dt, with ∫ = 1 − cos α for l = 0 and
  // (P_{l−1}(c) − P_{l+1}(c)) / (2l + 1) for l ≥ 1. Its edge is resolved by 8×8 sub-samples.
  const Vec3 n = glm::normalize(Vec3{-0.3, 0.5, 0.8});
  const double alpha = 0.35, c = std::cos(alpha);
  double y[kMaxShCoeffs];
  EvalShBasis(n, 16, y);
  ShCoeffs want = Zero(16);
  for (int i = 0; i < 16; ++i) {
    const int l = ShBandOf(i);
    const double integral = l == 0 ? 1 - c : (LegendreP(l - 1, c) - LegendreP(l + 1, c)) / (2 * l + 1);
    want.c[i][0] = want.c[i][1] = want.c[i][2] = kTwoPi * y[i] * integral;
  }
  for (const ProjectionShape& s : {ProjectionShape{Layout::Cube, 128, 128}, ProjectionShape{Layout::LatLong, 512, 256}}) {
    const EnvMap map = FootprintMap(s.layout, s.w, s.h, 8, [&](const Vec3& d) { return glm::dot(n, d) >= c ? 1.0 : 0.0; });
    const double e = MaxRelativeError(ProjectEnvMap(map, 16), want);
    std::printf("[figure] disc light (radius %.2f rad) from %s %dx%d: max relative error %.2e\n", alpha, LayoutName(s.layout), s.w, s.h, e);
    EXPECT_LT(e, 1e-3) << LayoutName(s.layout);
  }
}

TEST(ShProjection, WeightedSamplesConvergeToTheProjection) {
  // A spherical Fibonacci set with weights 4π/N: the quasi-Monte Carlo projection of a
  // band-limited function approaches its coefficients as N grows.
  std::mt19937 rng(11);
  const ShCoeffs want = testing::RandomCoefficients(9, rng);
  double previous = INFINITY;
  for (int n : {64, 1024, 16384}) {
    ShAccumulator acc(9);
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
      const Vec3 d{r * std::cos(golden * k), r * std::sin(golden * k), z};
      acc.Add(d, EvaluateSh(want, d), kFourPi / n);
    }
    const double e = MaxRelativeError(acc.Sum(), want);
    EXPECT_LT(e, previous) << n;
    previous = e;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(ShProjection, ThreadCountDoesNotChangeTheBits) {
  std::mt19937 rng(5);
  const ShCoeffs f = testing::RandomCoefficients(16, rng);
  const EnvMap map = testing::MapOf(Layout::LatLong, 256, 128, [&](const Vec3& d) { return EvaluateSh(f, d); });
  const ShCoeffs a = ProjectEnvMap(map, 16);
  ShCoeffs b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = ProjectEnvMap(map, 16);
  }
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a.c[i][c], b.c[i][c]);
}

}  // namespace
}  // namespace probebake
