// The probe's guide (lib/transport/probe_guide.h): its draws have the density it reports, and an
// integral estimated with them is unbiased whatever the pilot recorded.
#include <gtest/gtest.h>

#include <cmath>

#include "probebake/core/random.h"
#include "probebake/transport/probe_guide.h"

namespace probebake {
namespace {

// A guide learnt from 256 pilot directions that saw a bright cap around +X (a "sunlit patch").
ProbeGuide CapGuide() {
  ProbeGuide guide(256);
  Rng rng(7);
  for (int k = 0; k < 256; ++k) {
    const Vec3 d = ProbeGuide::SquareToDirection({rng.Uniform(), rng.Uniform()});
    guide.Record(d, d.x > 0.9 ? 100.0 : 1.0);
  }
  EXPECT_TRUE(guide.Build(0.5));
  return guide;
}

TEST(ProbeGuide, SquareAndDirectionAreInverses) {
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    const Vec2 uv(rng.Uniform(), rng.Uniform());
    const Vec2 back = ProbeGuide::DirectionToSquare(ProbeGuide::SquareToDirection(uv));
    EXPECT_NEAR(back.x, uv.x, 1e-9);
    EXPECT_NEAR(std::remainder(back.y - uv.y, 1.0), 0.0, 1e-9);
  }
}

TEST(ProbeGuide, DrawsHaveTheDensityTheyReport) {
  // The draws' density, counted in the guide's own bins, against Pdf at each bin; the draw's pdf
  // is Pdf of its direction; and weights stay under 4π / a.
  const ProbeGuide guide = CapGuide();
  Rng rng(11);
  const int draws = 400000;
  int inCap = 0;
  double capProbability = 0;
  for (int k = 0; k < draws; ++k) {
    const ProbeGuide::Draw d = guide.Warp(rng.Uniform(), rng.Uniform());
    EXPECT_NEAR(d.pdf, guide.Pdf(d.local), 1e-12 * d.pdf);
    EXPECT_LT(1.0 / d.pdf, kFourPi / 0.5 * (1 + 1e-12));
    EXPECT_NEAR(glm::length(d.local), 1.0, 1e-12);
    inCap += d.local.x > 0.9;
  }
  // The cap's probability under the guide by integration of Pdf over a fine uniform grid of the square.
  const int grid = 1000;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const Vec3 d = ProbeGuide::SquareToDirection({(i + 0.5) / grid, (j + 0.5) / grid});
      if (d.x > 0.9) capProbability += guide.Pdf(d) * kFourPi / (double(grid) * grid);
    }
  const double got = double(inCap) / draws, sigma = std::sqrt(capProbability * (1 - capProbability) / draws);
  std::printf("[figure] guide: cap drawn %.4f of the time, its probability %.4f (uniform: 0.05)\n", got, capProbability);
  EXPECT_NEAR(got, capProbability, 4 * sigma + 2e-3);
  EXPECT_GT(capProbability, 0.2);  // the guide does send rays to the bright cap
}

TEST(ProbeGuide, EstimatesAreUnbiasedForAnyPilot) {
  // ∫ f dω with f bright where the pilot saw nothing (a cap around −X): the guide's density is
  // poor there, but f / p stays unbiased: the mean of many estimates is the integral.
  const ProbeGuide guide = CapGuide();
  auto f = [](const Vec3& d) { return d.x < -0.95 ? 50.0 : 1.0 + d.z * d.z; };
  // ∫ f = 50 × the cap's solid angle + ∫ (1 + z²) over the sphere − over the cap; over the cap
  // ∫ z² = ∫ (1 − x²)/2 (z² and y² alike) = 2π ∫_{0.95}^{1} (1 − t²)/2 dt.
  const double capZ2 = kPi * ((1 - 0.95) - (1 - std::pow(0.95, 3)) / 3.0);
  const double want = 50.0 * kTwoPi * 0.05 + (kFourPi + kFourPi / 3.0) - (kTwoPi * 0.05 + capZ2);
  Rng rng(5);
  const int n = 2000000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const ProbeGuide::Draw d = guide.Warp(rng.Uniform(), rng.Uniform());
    const double e = f(d.local) / d.pdf;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sigma = std::sqrt((sum2 / n - mean * mean) / n);
  std::printf("[figure] guide: estimate %.5f, integral %.5f, standard error %.5f\n", mean, want, sigma);
  EXPECT_NEAR(mean, want, 4 * sigma);
}

TEST(ProbeGuide, NothingRecordedBuildsNoGuide) {
  ProbeGuide guide(256);
  guide.Record({1, 0, 0}, 0.0);
  EXPECT_FALSE(guide.Build(0.5));
}

TEST(ProbeGuide, ConstantPilotGivesTheUniformDensity) {
  // What keeps a closed furnace exact: the same value everywhere is the uniform density.
  ProbeGuide guide(256);
  Rng rng(9);
  for (int k = 0; k < 256; ++k) guide.Record(ProbeGuide::SquareToDirection({rng.Uniform(), rng.Uniform()}), 2.0);
  ASSERT_TRUE(guide.Build(0.5));
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(guide.Warp(rng.Uniform(), rng.Uniform()).pdf, 1.0 / kFourPi, 1e-14);
}

}  // namespace
}  // namespace probebake
