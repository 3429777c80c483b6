// Reflection-probe captures of analytic scenes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "probebake/transport/capture.h"
#include "scene_builders.h"

namespace probebake {
namespace {

// The world a capture reads; the tracer and the sky outlive it.
BakeWorld WorldOf(const RayTracer& tracer, const Environment& sky) {
  BakeWorld w;
  w.tracer = &tracer;
  w.environment = &sky;
  return w;
}

TEST(Capture, SkyOverABlackFloorIsTheSkyAboveAndBlackBelow) {
  // Every ray above the horizon sees the sky Ls, every ray below the black floor: texels wholly
  // above are Ls, wholly below 0, exactly.
  Scene s;
  testing::AddQuad(s, {-1e4, 0, 1e4}, {1e4, 0, 1e4}, {1e4, 0, -1e4}, {-1e4, 0, -1e4}, testing::AddMaterial(s, {0, 0, 0}));
  const RayTracer tracer(s);
  const Environment sky(Vec3{1.5, 1.0, 0.5}, {0, 0, 0});
  BakeWorld w = WorldOf(tracer, sky);
  const EnvMap cube = CaptureCube(w, {0, 1, 0}, 16, 4, 1);
  const Image& top = cube.faces[2];     // +Y
  const Image& bottom = cube.faces[3];  // −Y
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      EXPECT_FLOAT_EQ(top.Texel(i, j)[0], 1.5f);
      EXPECT_FLOAT_EQ(top.Texel(i, j)[2], 0.5f);
      EXPECT_FLOAT_EQ(bottom.Texel(i, j)[1], 0.0f);
    }
}

TEST(Capture, FurnaceIsUniform) {
  // Closed box, emission Le, albedo ρ, one bounce: Le (1 + ρ) in every texel, up to the noise of
  // 64 rays per texel mixing emitter and bounce sampling.
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(s, {0.5, 0.5, 0.5}, {2, 2, 2}), true);
  const RayTracer tracer(s);
  const Environment black;
  BakeWorld w = WorldOf(tracer, black);
  w.bounces = 1;
  const EnvMap cube = CaptureCube(w, {0.2, 0, -0.1}, 8, 64, 3);
  double sum = 0;
  for (const Image& f : cube.faces)
    for (size_t t = 0; t < f.TexelCount(); ++t) {
      EXPECT_NEAR(f.Data()[4 * t], 3.0, 0.3);
      sum += f.Data()[4 * t];
    }
  EXPECT_NEAR(sum / (6 * 64), 3.0, 0.02);
}

// Black vertical strips on the plane z = 1 under a white sky, seen from the origin: on face +Z
// (direction (2s − 1, 1 − 2t, 1)) each strip covers texel columns [a, b) exactly, whole rows, so
// a texel's exact value is the part of [i, i + 1) outside every strip, and its outlines run along
// the face's t axis, through the texels at the fractions below.
struct Strips {
  static constexpr int kSize = 16;
  std::vector<std::pair<double, double>> columns = {{1.13, 3.41}, {5.62, 7.87}, {9.29, 11.55}, {13.74, 15.08}};
  Scene scene;
  Strips() {
    const int black = testing::AddMaterial(scene, {0, 0, 0});
    for (const auto& [a, b] : columns) {
      const double xa = 2.0 * a / kSize - 1.0, xb = 2.0 * b / kSize - 1.0;
      testing::AddQuad(scene, {xa, -2, 1}, {xb, -2, 1}, {xb, 2, 1}, {xa, 2, 1}, black);
    }
  }
  double Exact(int i) const {
    double covered = 0;
    for (const auto& [a, b] : columns) covered += std::max(0.0, std::min(b, i + 1.0) - std::max(a, double(i)));
    return 1.0 - covered;
  }
};

TEST(Capture, AnOutlineAlongAFaceAxisIsLessNoisyThanOnAJitteredGrid) {
  // At 16 samples the jittered 4 × 4 grid this replaced had 4 independent points in the column of
  // cells an outline crosses: a texel's squared error 4 p (1 − p) / 16², p the outline's place in
  // that cell. Multi-jittered points put one sample in each of 16 column strata, so one sample
  // decides: q (1 − q) / 16², about a quarter on average. Asserted loosely: under half the
  // jittered grid's expected error, over 8 seeds × 128 outline texels; unbiased; and every texel
  // the outlines miss exact.
  const Strips strips;
  const RayTracer tracer(strips.scene);
  const Environment sky(Vec3{1, 1, 1}, {0, 0, 0});
  BakeWorld w = WorldOf(tracer, sky);
  w.bounces = 0;
  constexpr int kSamples = 16, kGrid = 4, n = Strips::kSize;
  double squared = 0, signedSum = 0, jitteredExpected = 0;
  int outlineTexels = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const EnvMap cube = CaptureCube(w, {0, 0, 0}, n, kSamples, seed);
    const Image& face = cube.faces[4];  // +Z
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double exact = strips.Exact(i), got = face.Texel(i, j)[0];
        if (exact == 0.0 || exact == 1.0) {
          ASSERT_NEAR(got, exact, 1e-6) << i << "," << j;
          continue;
        }
        squared += (got - exact) * (got - exact);
        signedSum += got - exact;
        ++outlineTexels;
        for (const auto& [a, b] : strips.columns)
          for (double edge : {a, b})
            if (edge > i && edge < i + 1) {
              const double p = edge * kGrid - std::floor(edge * kGrid);
              jitteredExpected += kGrid * p * (1 - p) / (kSamples * kSamples);
            }
      }
  }
  ASSERT_EQ(outlineTexels, 8 * 8 * n);
  const double mse = squared / outlineTexels, jittered = jitteredExpected / outlineTexels;
  EXPECT_LT(mse, 0.5 * jittered) << "multi-jittered " << mse << ", a jittered grid's expectation " << jittered;
  EXPECT_GT(mse, 0.0);
  EXPECT_NEAR(signedSum / outlineTexels, 0.0, 0.004);
}

TEST(Capture, TheSameBitsForAnyThreadCount) {
  const Strips strips;
  const RayTracer tracer(strips.scene);
  const Environment sky(Vec3{1, 0.5, 0.25}, {0, 0, 0});
  BakeWorld w = WorldOf(tracer, sky);
  auto capture = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    return CaptureCube(w, {0.1, -0.2, 0.05}, 8, 12, 5);  // 12: a 3 × 4 grid
  };
  const EnvMap one = capture(1), two = capture(2);
  for (size_t f = 0; f < one.faces.size(); ++f)
    EXPECT_EQ(std::memcmp(one.faces[f].Data(), two.faces[f].Data(), one.faces[f].TexelCount() * 4 * sizeof(float)), 0) << "face " << f;
}

}  // namespace
}  // namespace probebake
