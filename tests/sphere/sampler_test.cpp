// The bilinear lookup is continuous where a layout's image has an edge that the sphere does not:
// cube edges and corners, the lat-long seam and poles, the octahedral fold.
#include <gtest/gtest.h>

#include <random>

#include "probebake/core/error.h"
#include "probebake/sphere/cube.h"
#include "probebake/sphere/env_map.h"
#include "probebake/sphere/sampler_detail.h"
#include "test_support.h"

namespace probebake {
namespace {

// A smooth test signal on the sphere (gradient magnitude ≤ ~2).
double Signal(const Vec3& d) { return 1.0 + 0.5 * d.x + 0.3 * d.y * d.z + 0.4 * d.z * d.z - 0.2 * d.y; }

EnvMap FillWithSignal(Layout layout, int w, int h) {
  EnvMap map = MakeEnvMap(layout, w, h);
  for (int f = 0; f < map.FaceCount(); ++f)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double v = Signal(TexelPointToDirection(layout, w, h, {f, i + 0.5, j + 0.5}));
        float* t = map.faces[f].Texel(i, j);
        t[0] = t[1] = t[2] = float(v);
      }
  return map;
}

// Two directions 1e-7 rad apart on either side of a seam must read (nearly) the same value: a
// lookup that clamps at the image edge instead would jump by ~gradient × texel ≈ 0.05 here.
constexpr double kSeamStep = 1e-7;
constexpr double kMaxJump = 1e-4;
// And the value must be the signal's, to within the bilinear error of a 32-texel map.
constexpr double kMaxError = 0.03;

void ExpectContinuousAcross(const EnvSampler& s, const Vec3& onSeam, const Vec3& across, const char* what) {
  const Vec3 a = glm::normalize(onSeam + kSeamStep * across);
  const Vec3 b = glm::normalize(onSeam - kSeamStep * across);
  const double va = s.Bilinear(a).r, vb = s.Bilinear(b).r;
  EXPECT_NEAR(va, vb, kMaxJump) << what << " at dir " << onSeam;
  EXPECT_NEAR(va, Signal(a), kMaxError) << what << " at dir " << onSeam;
}

TEST(Sampler, CubeEdgesAndCornersAreContinuous) {
  const EnvMap map = FillWithSignal(Layout::Cube, 32, 32);
  const EnvSampler s(map);
  // Every edge of the cube is where two of |x|, |y|, |z| are equal and largest; step across it.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.999, 0.999);
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      for (double sa : {-1.0, 1.0})
        for (double sb : {-1.0, 1.0})
          for (int k = 0; k < 50; ++k) {
            const int c = 3 - a - b;
            const Vec3 onEdge = sa * axes[a] + sb * axes[b] + u(rng) * axes[c];
            ExpectContinuousAcross(s, glm::normalize(onEdge), sa * axes[a] - sb * axes[b], "cube edge");
          }
  // The eight corners, approached from each of the three faces.
  for (double x : {-1.0, 1.0})
    for (double y : {-1.0, 1.0})
      for (double z : {-1.0, 1.0}) {
        const Vec3 corner = glm::normalize(Vec3{x, y, z});
        const double v0 = s.Bilinear(glm::normalize(Vec3{x * (1 + 1e-7), y, z})).r;
        const double v1 = s.Bilinear(glm::normalize(Vec3{x, y * (1 + 1e-7), z})).r;
        const double v2 = s.Bilinear(glm::normalize(Vec3{x, y, z * (1 + 1e-7)})).r;
        EXPECT_NEAR(v0, v1, kMaxJump) << "corner " << corner;
        EXPECT_NEAR(v1, v2, kMaxJump) << "corner " << corner;
        EXPECT_NEAR(v0, Signal(corner), kMaxError) << "corner " << corner;
      }
}

TEST(Sampler, LatLongSeamAndPolesAreContinuous) {
  const EnvMap map = FillWithSignal(Layout::LatLong, 64, 32);
  const EnvSampler s(map);
  // The seam u = 0 ≡ 1 is the half-plane x < 0, z = 0: step across it in z.
  for (int k = -19; k <= 19; ++k) {
    const double y = 0.05 * k;
    const Vec3 onSeam = glm::normalize(Vec3{-std::sqrt(1 - y * y), y, 0.0});
    ExpectContinuousAcross(s, onSeam, {0, 0, 1}, "lat-long seam");
  }
  // Through each pole along many great circles.
  for (double pole : {-1.0, 1.0})
    for (int k = 0; 0.1 * k < kPi; ++k) {
      const double phi = 0.1 * k;
      ExpectContinuousAcross(s, {0, pole, 0}, {std::cos(phi), 0, std::sin(phi)}, "lat-long pole");
    }
}

TEST(Sampler, OctahedralFoldIsContinuous) {
  const EnvMap map = FillWithSignal(Layout::Octahedral, 32, 32);
  const EnvSampler s(map);
  // The square's outer edges are the lower hemisphere's creases x = 0 or y = 0 (z < 0).
  for (int k = -19; k <= 19; ++k) {
    const double t = 0.05 * k;
    const double z = -std::sqrt(1 - t * t);
    ExpectContinuousAcross(s, {t, 0, z}, {0, 1, 0}, "octahedral crease y=0");
    ExpectContinuousAcross(s, {0, t, z}, {1, 0, 0}, "octahedral crease x=0");
  }
}

TEST(Sampler, ReproducesAConstantEverywhere) {
  // A constant map must read back as the constant at any direction, rim and seams included.
  for (Layout layout : {Layout::LatLong, Layout::Cube, Layout::MirrorBall, Layout::Angular, Layout::Octahedral}) {
    const int w = layout == Layout::LatLong ? 32 : 16, h = 16;
    EnvMap map = MakeEnvMap(layout, w, h);
    for (auto& face : map.faces)
      for (size_t t = 0; t < face.TexelCount(); ++t) face.Data()[4 * t] = 2.5f;
    const EnvSampler s(map);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n;
    for (int k = 0; k < 2000; ++k) {
      const Vec3 d = glm::normalize(Vec3{n(rng), n(rng), n(rng)});
      ASSERT_FLOAT_EQ(s.Bilinear(d).r, 2.5f) << LayoutName(layout) << " dir " << d;
    }
  }
}

TEST(Sampler, RefusesCubesWhoseFacesAreNotSquareOrOfOneSize) {
  // Filling a cube's border indexes every face by its side: 8x4 faces read past the images.
  EnvMap cube = MakeEnvMap(Layout::Cube, 8, 8);
  for (Image& face : cube.faces) face = Image(8, 4);
  EXPECT_THROW(EnvSampler{cube}, Error);
  cube = MakeEnvMap(Layout::Cube, 8, 8);
  cube.faces[3] = Image(4, 4);
  EXPECT_THROW(EnvSampler{cube}, Error);
  cube.faces.pop_back();
  EXPECT_THROW(EnvSampler{cube}, Error);
  EXPECT_NO_THROW(EnvSampler{MakeEnvMap(Layout::Cube, 8, 8)});
}

}  // namespace
}  // namespace probebake
