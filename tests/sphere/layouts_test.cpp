// Every layout of CONVENTIONS.md as a direction ↔ texel pair: round trips both ways, the fixed
// points the contract names, and exact texel solid angles that sum to 4π.
#include <gtest/gtest.h>

#include <random>

#include "probebake/sphere/angular.h"
#include "probebake/sphere/cube.h"
#include "probebake/sphere/env_map.h"
#include "probebake/sphere/latlong.h"
#include "probebake/sphere/mirror_ball.h"
#include "probebake/sphere/octahedral.h"
#include "test_support.h"

namespace probebake {
namespace {

// Round trips lose only rounding: 1e-9 is far above double's error and far below a texel.
constexpr double kRoundTripTolerance = 1e-9;
// Lat-long uses FastAtan2 (core/fast_atan.h, good to 3e-9 rad).
constexpr double kLatLongRoundTripTolerance = 1e-8;
// The mirror ball squeezes the whole back hemisphere towards the rim: near −Z a texel position
// error ε becomes an angle error ~ε / sqrt(1 + z), so its round trip is looser.
constexpr double kMirrorBallRoundTripTolerance = 1e-6;

Vec3 RandomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(Vec3{n(rng), n(rng), n(rng)});
}

struct LayoutCase {
  Layout layout;
  int width, height;
};

class LayoutTest : public ::testing::TestWithParam<LayoutCase> {};

TEST_P(LayoutTest, DirectionToTexelToDirection) {
  const auto [layout, w, h] = GetParam();
  std::mt19937_64 rng(7);
  for (int k = 0; k < 20000; ++k) {
    const Vec3 d = RandomDirection(rng);
    // The mirror ball is singular at −Z (the whole rim): stay a little away from it.
    if (layout == Layout::MirrorBall && d.z < -0.9999) continue;
    const TexelPoint p = DirectionToTexelPoint(layout, w, h, d);
    ASSERT_GE(p.x, 0.0) << "dir " << d;
    ASSERT_LE(p.x, double(w)) << "dir " << d;
    ASSERT_GE(p.y, 0.0) << "dir " << d;
    ASSERT_LE(p.y, double(h)) << "dir " << d;
    const Vec3 back = TexelPointToDirection(layout, w, h, p);
    const double tolerance = layout == Layout::MirrorBall ? kMirrorBallRoundTripTolerance
                             : layout == Layout::LatLong  ? kLatLongRoundTripTolerance
                                                          : kRoundTripTolerance;
    ASSERT_NEAR(glm::length(back - d), 0.0, tolerance) << "dir " << d << " -> (" << p.face << ", " << p.x << ", " << p.y << ") -> " << back;
  }
}

TEST_P(LayoutTest, TexelCentreToDirectionToTexel) {
  const auto [layout, w, h] = GetParam();
  const int faces = layout == Layout::Cube ? 6 : 1;
  for (int f = 0; f < faces; ++f)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        if (!TexelInDomain(layout, w, h, i, j)) continue;
        const TexelPoint p{f, i + 0.5, j + 0.5};
        const Vec3 d = TexelPointToDirection(layout, w, h, p);
        ASSERT_NEAR(glm::length(d), 1.0, 1e-12);
        const TexelPoint q = DirectionToTexelPoint(layout, w, h, d);
        ASSERT_EQ(q.face, f) << "texel " << i << "," << j << " dir " << d;
        ASSERT_NEAR(q.x, p.x, 1e-7) << "texel " << i << "," << j << " dir " << d;
        ASSERT_NEAR(q.y, p.y, 1e-7) << "texel " << i << "," << j << " dir " << d;
      }
}

// ∫ dω over the sphere = 4π: the exact texel solid angles must add up to it.
TEST_P(LayoutTest, TexelSolidAnglesSumToFourPi) {
  const auto [layout, w, h] = GetParam();
  const int faces = layout == Layout::Cube ? 6 : 1;
  double sum = 0.0;
  for (int f = 0; f < faces; ++f)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double omega = TexelSolidAngle(layout, w, h, f, i, j);
        ASSERT_GE(omega, 0.0);
        sum += omega;
      }
  EXPECT_NEAR(sum, kFourPi, 1e-6) << LayoutName(layout) << " " << w << "x" << h;
}

// The point Jacobian integrated over an interior texel (midpoint rule, 16×16) gives its solid angle.
TEST_P(LayoutTest, JacobianIntegratesToTexelSolidAngle) {
  const auto [layout, w, h] = GetParam();
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) {
    const int i = std::uniform_int_distribution<int>(0, w - 1)(rng);
    const int j = std::uniform_int_distribution<int>(0, h - 1)(rng);
    if (IsDiscLayout(layout)) {  // skip the texels the rim cuts: the Jacobian is 0 beyond it
      const Vec2 c{2.0 * (i + 0.5) / w - 1.0, 1.0 - 2.0 * (j + 0.5) / h};
      if (glm::length(c) > 1.0 - 3.0 / w) continue;
    }
    double sum = 0.0;
    constexpr int n = 16;
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) sum += TexelJacobian(layout, w, h, {0, i + (a + 0.5) / n, j + (b + 0.5) / n});
    sum /= n * n;
    const double exact = TexelSolidAngle(layout, w, h, 0, i, j);
    EXPECT_NEAR(sum, exact, 2e-3 * exact) << LayoutName(layout) << " texel " << i << "," << j;
  }
}

INSTANTIATE_TEST_SUITE_P(Layouts, LayoutTest,
                         ::testing::Values(LayoutCase{Layout::LatLong, 64, 32}, LayoutCase{Layout::LatLong, 37, 19}, LayoutCase{Layout::Cube, 16, 16},
                                           LayoutCase{Layout::Cube, 15, 15}, LayoutCase{Layout::MirrorBall, 64, 64},
                                           LayoutCase{Layout::MirrorBall, 33, 33}, LayoutCase{Layout::Angular, 64, 64},
                                           LayoutCase{Layout::Angular, 33, 33}, LayoutCase{Layout::Octahedral, 32, 32},
                                           LayoutCase{Layout::Octahedral, 17, 17}),
                         [](const auto& test) {
                           return std::string(LayoutName(test.param.layout)) + "_" + std::to_string(test.param.width) + "x" +
                                  std::to_string(test.param.height);
                         });

// ---- The fixed points CONVENTIONS.md names -------------------------------------------------

TEST(LatLong, ContractPoints) {
  // Image centre = +X, u = 0.75 = +Z, u = 0.25 = −Z, v = 0 is +Y.
  EXPECT_NEAR(glm::length(LatLongToDirection({0.5, 0.5}) - Vec3{1, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(glm::length(LatLongToDirection({0.75, 0.5}) - Vec3{0, 0, 1}), 0, 1e-12);
  EXPECT_NEAR(glm::length(LatLongToDirection({0.25, 0.5}) - Vec3{0, 0, -1}), 0, 1e-12);
  EXPECT_NEAR(glm::length(LatLongToDirection({0.3, 0.0}) - Vec3{0, 1, 0}), 0, 1e-12);
  EXPECT_NEAR(DirectionToLatLong({0, 0, 1}).x, 0.75, 1e-12);
  EXPECT_NEAR(DirectionToLatLong({0, -1, 0}).y, 1.0, 1e-12);
}

TEST(Cube, FaceTableOfConventions) {
  // Texel (s, t) of each face, sc = 2s − 1, tc = 2t − 1, against the table written out.
  const double s = 0.8, t = 0.3, sc = 2 * s - 1, tc = 2 * t - 1;
  const Vec3 expected[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc}, {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
  for (int f = 0; f < 6; ++f) {
    EXPECT_NEAR(glm::length(CubeToDirection(CubeFace(f), s, t) - expected[f]), 0, 1e-12) << "face " << f;
    const CubeAddress a = DirectionToCube(expected[f]);
    EXPECT_EQ(int(a.face), f);
    EXPECT_NEAR(a.s, s, 1e-12);
    EXPECT_NEAR(a.t, t, 1e-12);
  }
}

TEST(Cube, CentreTexelSolidAngleMatchesSmallAngleLimit) {
  // At a face centre dω ≈ (2/N)² (the texel is square to the view ray).
  const int n = 512;
  // Texel n/2 has a corner at the centre, so it sits (1/N, 1/N) off it: relative error O(3/N²).
  EXPECT_NEAR(CubeTexelSolidAngle(n, n / 2, n / 2), 4.0 / (n * n), 3e-5 * 4.0 / (n * n));
  EXPECT_LT(CubeTexelSolidAngle(n, n / 2, n / 2), 4.0 / (n * n));
}

TEST(MirrorBall, ContractPoints) {
  // Centre = +Z (towards the camera), image right = +X, up = +Y, rim = −Z.
  EXPECT_NEAR(glm::length(MirrorBallToDirection({0, 0}) - Vec3{0, 0, 1}), 0, 1e-12);
  EXPECT_NEAR(glm::length(MirrorBallToDirection({1, 0}) - Vec3{0, 0, -1}), 0, 1e-12);
  // r = sin 45°: the normal is 45° off +Z, so the reflection is 90° off: +X.
  EXPECT_NEAR(glm::length(MirrorBallToDirection({std::sqrt(0.5), 0}) - Vec3{1, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(glm::length(MirrorBallToDirection({0, std::sqrt(0.5)}) - Vec3{0, 1, 0}), 0, 1e-12);
}

TEST(Angular, ContractPoints) {
  // Angle from the centre is linear in radius: r = 0.5 is 90° off +Z.
  EXPECT_NEAR(glm::length(AngularToDirection({0.5, 0}) - Vec3{1, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(glm::length(AngularToDirection({0, 0.5}) - Vec3{0, 1, 0}), 0, 1e-12);
  EXPECT_NEAR(glm::length(AngularToDirection({0, 0}) - Vec3{0, 0, 1}), 0, 1e-12);
  EXPECT_NEAR(glm::length(AngularToDirection({0, -1}) - Vec3{0, 0, -1}), 0, 1e-12);
}

TEST(Octahedral, ContractPoints) {
  // uv centre = +Z, corners = −Z, edge midpoints ±X, ±Y on the equator's middle of each side.
  EXPECT_NEAR(glm::length(OctahedralToDirection({0.5, 0.5}) - Vec3{0, 0, 1}), 0, 1e-12);
  for (Vec2 corner : {Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}, Vec2{1, 1}})
    EXPECT_NEAR(glm::length(OctahedralToDirection(corner) - Vec3{0, 0, -1}), 0, 1e-12);
  EXPECT_NEAR(glm::length(OctahedralToDirection({1.0, 0.5}) - Vec3{1, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(glm::length(OctahedralToDirection({0.5, 1.0}) - Vec3{0, 1, 0}), 0, 1e-12);
  // Encode of a lower-hemisphere direction folds: (x, y, −z) with x, y > 0 lands outside the diamond.
  const Vec2 uv = DirectionToOctahedral(glm::normalize(Vec3{0.3, 0.2, -0.5}));
  const Vec2 p = 2.0 * uv - 1.0;
  EXPECT_GT(std::abs(p.x) + std::abs(p.y), 1.0);
}

}  // namespace
}  // namespace probebake
