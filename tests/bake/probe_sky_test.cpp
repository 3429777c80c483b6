// The probe's own view of the sky (probe_bake.cpp: the sky's exact projection, uniform rays for
// the blocked sky outside its peaks, stratified shadow rays for the peaks), on the real corpus and
// on two scenes not laid out for the tool (real_scenes.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "probebake/transport/probe_bake.h"
#include "probe_accuracy.h"
#include "real_scenes.h"
#include "scene_builders.h"
#include "probebake/sh/projection.h"
#include "probebake/sh/rotation.h"
#include "test_support.h"

namespace probebake {
namespace {

using testing::BakePoints;
using testing::CorpusMaps;
using testing::ReadCorpusMap;
using testing::ReadCorpusMapNamed;
using testing::RelativeRmsError;
using testing::ShLuminance;
using testing::SkyWorld;

TEST(ProbeSky, ClearViewGivesTheMapsProjectionForEveryCorpusMap) {
  // Nothing near the probe (one 1 cm quad 1 km below, which no ray finds): every ray escapes, and
  // the probe is the map's own projection (what `sh` computes) at any ray count; the rays add
  // nothing and no shadow ray is blocked.
  Scene far;
  testing::AddQuad(far, {0, -1000, 0.01}, {0.01, -1000, 0.01}, {0.01, -1000, 0}, {0, -1000, 0}, testing::AddMaterial(far, {0.5, 0.5, 0.5}));
  for (const auto& c : CorpusMaps()) {
    const EnvMap map = ReadCorpusMap(c);
    const ShCoeffs want = ProjectEnvMap(map, 9);
    const SkyWorld w(far, Environment(map, 1.0, 0.0, {0, 0, 0}));
    for (int rays : {16, 1024}) {
      ProbeBakeSettings s;
      s.rays = rays;
      const BakedProbe p = BakePoints(w.world, {{0.3, 1.0, -2.0}}, s)[0];
      double worst = 0;
      for (int i = 0; i < 9; ++i)
        for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(p.sh.c[i][ch] - want.c[i][ch]) / std::abs(ShLuminance(want.c[0])));
      EXPECT_LT(worst, 1e-4) << c.name << " at " << rays << " rays";
    }
  }
}

TEST(ProbeSky, ProjectionAppliesIntensityYawAndAmbientAsTheRaysSeeThem) {
  // Environment::Projection against an independent quadrature of Radiance(d) Y(d) itself: a
  // million-point Fibonacci sum over the turned map (a 64 × 32 map with a bright lobe off +X, so
  // that a yaw of the wrong sign moves the lobe and fails by far more than the quadrature's error).
  EnvMap map = MakeEnvMap(Layout::LatLong, 64, 32);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 64; ++i) {
      const Vec3 d = TexelPointToDirection(Layout::LatLong, 64, 32, {0, i + 0.5, j + 0.5});
      const double lobe = std::exp(8.0 * (glm::dot(d, glm::normalize(Vec3{1, 0.5, 0.4})) - 1.0));
      float* t = map.faces[0].Texel(i, j);
      t[0] = float(0.2 + 5 * lobe), t[1] = float(0.3 + 3 * lobe), t[2] = float(0.4 + lobe);
    }
  const Environment sky(map, 1.7, 35.0, {0.05, 0.1, 0.2});
  const ShCoeffs got = sky.Projection(9);
  const int n = 1 << 20;
  ShAccumulator acc(9);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
    const Vec3 d{r * std::cos(golden * k), r * std::sin(golden * k), z};
    const Vec3 l = sky.Radiance(d);
    acc.Add(d, {l.x, l.y, l.z}, kFourPi / n);
  }
  const double rel = RelativeRmsError(got, acc.Sum());
  std::printf("[figure] projection with intensity, yaw and ambient against a 2^20-point quadrature: relative RMS %.2e\n", rel);
  EXPECT_LT(rel, 1e-3);
  // The same map without the yaw differs by far more: the test can tell.
  EXPECT_GT(RelativeRmsError(Environment(map, 1.7, 0.0, {0.05, 0.1, 0.2}).Projection(9), acc.Sum()), 0.02);
}

TEST(ProbeSky, EstimatorAgreesWithThePlainSumOfTheRaysAtHighRayCounts) {
  // The reference of the accuracy figures is the estimator at many rays; it is checked here
  // against the plain sum Σ L(d_k) Y(d_k) 4π/N of the same rays and paths (an independent
  // estimate of the same integral, unbiased, no projection, no peak draws, no mean sky) on skies
  // smooth enough for the plain sum to converge, at 32,768 rays: both see the same surfaces, so
  // they differ only by the sky's part. Within 0.5% of |L_0| RMS in the open, 1.5% inside.
  for (const char* name : {"shared-courtyard", "city", "venice"}) {
    SCOPED_TRACE(name);
    const EnvMap map = ReadCorpusMapNamed(name);
    for (bool open : {true, false}) {
      const SkyWorld w(open ? testing::CityBlock() : testing::WindowedFlat(), Environment(map, 1.0, 0.0, {0, 0, 0}));
      const std::vector<Vec3> all = open ? testing::CityProbes() : testing::FlatProbes();
      const std::vector<Vec3> points = {all[0], all[3]};
      ProbeBakeSettings s;
      s.rays = 32768;
      const auto got = BakePoints(w.world, points, s);
      for (size_t p = 0; p < points.size(); ++p) {
        const double e = RelativeRmsError(testing::PlainProbeSum(w.world, points[p], s.rays, s.seed, p), got[p].sh);
        std::printf("[figure] %s, %s probe %zu: plain sum against the estimator at 32768 rays: %.4f\n", name, open ? "city" : "flat", p, e);
        EXPECT_LT(e, open ? 0.005 : 0.015) << p;
      }
    }
  }
}

// Default settings on both scenes against a reference of 65,536 rays, for two maps whose small
// bright sources made the plain sum alias worst: the error, and how much smaller it is than the
// plain sum's over the same rays. The whole corpus is swept by tests/bench/probe_accuracy
// (README), which quotes the medians and the worst cases.
TEST(ProbeSky, DefaultSettingsAreAccurateInTheOpenAndInside) {
  for (const char* name : {"shared-studio", "sun30k"}) {
    SCOPED_TRACE(name);
    const EnvMap map = ReadCorpusMapNamed(name);
    for (bool open : {true, false}) {
      const SkyWorld w(open ? testing::CityBlock() : testing::WindowedFlat(), Environment(map, 1.0, 0.0, {0, 0, 0}));
      const std::vector<Vec3> all = open ? testing::CityProbes() : testing::FlatProbes();
      const std::vector<Vec3> points(all.begin(), all.begin() + 3);
      ProbeBakeSettings reference;
      reference.rays = 65536;
      reference.seed = 99;
      const auto want = BakePoints(w.world, points, reference);
      const ProbeBakeSettings defaults;
      const auto got = BakePoints(w.world, points, defaults);
      double error = 0, plain = 0;
      for (size_t p = 0; p < points.size(); ++p) {
        EXPECT_TRUE(want[p].valid);
        error += std::pow(RelativeRmsError(got[p].sh, want[p].sh), 2) / points.size();
        plain +=
            std::pow(RelativeRmsError(testing::PlainProbeSum(w.world, points[p], defaults.rays, defaults.seed, p), want[p].sh), 2) / points.size();
      }
      error = std::sqrt(error);
      plain = std::sqrt(plain);
      std::printf("[figure] %s, %s at default settings: RMS error %.4f of |L_0| (the plain sum of the same rays: %.4f)\n", name,
                  open ? "city" : "flat", error, plain);
      EXPECT_LT(error, open ? 0.025 : 0.2);  // shared-studio 0.0216 and 0.184, sun30k 0.0118 and 0.062
      EXPECT_LT(error, open ? 0.25 * plain : 1.05 * plain);
    }
  }
}

TEST(ProbeSky, NoiseEstimateTracksTheTrueErrorOnRealScenes) {
  // The noise each probe reports against the true relative error of L_0's luminance (RMS over
  // 8 seeds and the probes, against a 65,536-ray reference) at 1024 rays: within 0.7–1.5×.
  const EnvMap map = ReadCorpusMapNamed("shared-studio");
  double estimated = 0, actual = 0;
  int n = 0;
  for (bool open : {true, false}) {
    const SkyWorld w(open ? testing::CityBlock() : testing::WindowedFlat(), Environment(map, 1.0, 0.0, {0, 0, 0}));
    const std::vector<Vec3> all = open ? testing::CityProbes() : testing::FlatProbes();
    const std::vector<Vec3> points(all.begin(), all.begin() + 3);
    ProbeBakeSettings s;
    s.rays = 65536;
    s.seed = 1234;
    const auto reference = BakePoints(w.world, points, s);
    s.rays = 1024;
    for (int seed = 1; seed <= 8; ++seed) {
      s.seed = uint64_t(seed);
      const auto got = BakePoints(w.world, points, s);
      for (size_t p = 0; p < got.size(); ++p, ++n) {
        estimated += got[p].noise * got[p].noise;
        actual += std::pow(ShLuminance(got[p].sh.c[0]) / ShLuminance(reference[p].sh.c[0]) - 1.0, 2);
      }
    }
  }
  estimated = std::sqrt(estimated / n);
  actual = std::sqrt(actual / n);
  std::printf("[figure] real scenes: noise estimate %.4f against the true relative error %.4f at 1024 rays (%.2f×)\n", estimated, actual,
              estimated / actual);
  EXPECT_GT(estimated, 0.7 * actual);
  EXPECT_LT(estimated, 1.5 * actual);
}

TEST(ProbeSky, MissedNoiseTargetIsCounted) {
  // A target no probe can reach within --max-rays is counted, with the worst noise; a loose one is not.
  const EnvMap map = ReadCorpusMapNamed("shared-studio");
  const SkyWorld w(testing::WindowedFlat(), Environment(map, 1.0, 0.0, {0, 0, 0}));
  const ProbeSet points = ProbeSet::Points({testing::FlatProbes()[0], testing::FlatProbes()[1]});
  ProbeBakeSettings s;
  s.rays = 64;
  s.maxRays = 128;
  s.noiseTarget = 1e-6;
  const ProbeBakeResult tight = BakeProbes(w.world, {points}, s);
  EXPECT_EQ(tight.missedNoiseTarget, 2u);
  double worst = 0;
  for (const BakedProbe& p : tight.sets[0]) {
    EXPECT_EQ(p.rays, 128);
    worst = std::max(worst, p.noise);
  }
  EXPECT_EQ(tight.worstNoise, worst);
  EXPECT_GT(worst, s.noiseTarget);
  s.noiseTarget = 10.0;
  const ProbeBakeResult loose = BakeProbes(w.world, {points}, s);
  EXPECT_EQ(loose.missedNoiseTarget, 0u);
  EXPECT_GT(loose.worstNoise, 0.0);
}

}  // namespace
}  // namespace probebake
