// Ringing, where truncated SH fails: a small bright disc, a grazing sun and sunset.exr, under every window, at
// 9 and 16 coefficients. `auto` must reach a non-negative reconstruction and keep the most peak of
// all the windows that do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/sh/projection.h"
#include "probebake/sh/window.h"
#include "sh_test_support.h"
#include "test_support.h"

namespace probebake {
namespace {

TEST(ShExtrema, FindsTheMinimumAndPeakOfAKnownFunction) {
  // f = Y_0 + 0.9·Y_2/K₁·... : c0 + c2·z has its extrema at ±Z exactly.
  ShCoeffs sh;
  sh.count = 4;
  sh.c[0] = {1, 1, 1};
  sh.c[2] = {2, 2, 2};
  const ShExtrema e = FindShExtrema(sh);
  const double k0 = 0.5 / std::sqrt(kPi), k1 = std::sqrt(3 / (4 * kPi));
  EXPECT_NEAR(e.minimum, k0 - 2 * k1, 1e-9);
  EXPECT_NEAR(e.peak, k0 + 2 * k1, 1e-9);
  EXPECT_NEAR(e.minimumAt.z, -1.0, 1e-4);
  EXPECT_NEAR(e.peakAt.z, 1.0, 1e-4);
}

struct RingingCase {
  std::string name;
  EnvMap map;
};

std::vector<RingingCase> RingingCases() {
  std::vector<RingingCase> cases;
  // A disc of 5° radius, 1000× brighter than a dim uniform background.
  const Vec3 n = glm::normalize(Vec3{0.2, 0.9, 0.3});
  const double c = std::cos(5.0 * kPi / 180.0);
  cases.push_back({"bright disc", testing::MapOf(Layout::LatLong, 512, 256, [&](const Vec3& d) {
                     const double v = glm::dot(n, d) >= c ? 1000.0 : 0.1;
                     return ShRgb{v, v, v};
                   })});
  // A grazing sun (README "Speed against accuracy", stability): a 0.5° disc of 1e5 nits 1° above
  // the horizon over 1, on texels of 0.35° so that the disc covers several.
  const Vec3 g{std::cos(kPi / 180.0), std::sin(kPi / 180.0), 0.0};
  const double cg = std::cos(0.5 * kPi / 180.0);
  cases.push_back({"grazing sun", testing::MapOf(Layout::LatLong, 1024, 512, [&](const Vec3& d) {
                     const double v = glm::dot(g, d) >= cg ? 1e5 : 1.0;
                     return ShRgb{v, v, v};
                   })});
  if (testing::SharedAvailable()) {
    LoadedEnvMap m = ReadEnvMap(testing::SharedPath("data/sunset.exr"), {});
    for (Image& face : m.map.faces) ReplaceBadTexels(face);
    cases.push_back({"sunset.exr", m.map});
  }
  return cases;
}

TEST(ShWindow, AutoReachesNonNegativeAndKeepsTheMostPeak) {
  for (const RingingCase& c : RingingCases())
    for (int count : {9, 16})
      for (bool irradiance : {false, true}) {
        ShCoeffs sh = ProjectEnvMap(c.map, count);
        if (irradiance) sh = RadianceToIrradiance(sh);
        double bestFeasiblePeak = -1;
        WindowedSh autoResult;
        for (ShWindow w : {ShWindow::None, ShWindow::Hann, ShWindow::Lanczos, ShWindow::Auto}) {
          const WindowedSh r = ApplyShWindow(sh, w);
          std::printf("[figure] %s, %d coefficients, %s, window %-7s: minimum %.4g (%.2f%% of peak), peak kept %.1f%%%s%s\n", c.name.c_str(), count,
                      irradiance ? "irradiance" : "radiance", ShWindowName(w), r.after.minimum, 100 * r.after.minimum / r.before.peak,
                      100 * r.peakKept, w == ShWindow::Auto ? ", chose " : "", w == ShWindow::Auto ? r.chosen.c_str() : "");
          if (w == ShWindow::Auto) autoResult = r;
          else if (r.after.minimum >= 0) bestFeasiblePeak = std::max(bestFeasiblePeak, r.peakKept);
        }
        EXPECT_GE(autoResult.after.minimum, 0.0) << c.name << " " << count;
        // Checked independently of the extremum search: 100,000 directions of a Fibonacci set.
        double denseMin = INFINITY;
        for (int k = 0; k < 100000; ++k) {
          const double z = 1.0 - (2.0 * k + 1.0) / 100000, r = std::sqrt(1.0 - z * z), a = k * kPi * (3.0 - std::sqrt(5.0));
          const ShRgb v = EvaluateSh(autoResult.sh, {r * std::cos(a), r * std::sin(a), z});
          denseMin = std::min({denseMin, v[0], v[1], v[2]});
        }
        EXPECT_GE(denseMin, -1e-9 * autoResult.after.peak) << c.name << " " << count;
        EXPECT_GE(autoResult.peakKept, bestFeasiblePeak - 1e-12) << c.name << " " << count;
        // The unwindowed series of these maps does ring below zero: the case the window is for.
        if (!irradiance) {
          EXPECT_LT(autoResult.before.minimum, 0.0) << c.name << " " << count;
        }
      }
}

TEST(ShWindow, FixedWindowsAreTheirFormulas) {
  ShCoeffs sh;
  sh.count = 16;
  for (auto& v : sh.c) v = {1, 1, 1};
  const WindowedSh h = ApplyShWindow(sh, ShWindow::Hann);
  const WindowedSh l = ApplyShWindow(sh, ShWindow::Lanczos);
  for (int band = 0; band < 4; ++band) {
    EXPECT_NEAR(h.bandFactor[band], 0.5 * (1 + std::cos(kPi * band / 4.0)), 1e-15);
    EXPECT_NEAR(l.bandFactor[band], band == 0 ? 1.0 : std::sin(kPi * band / 4.0) / (kPi * band / 4.0), 1e-15);
  }
  EXPECT_DOUBLE_EQ(h.sh.c[9][0], h.bandFactor[3]);
}

}  // namespace
}  // namespace probebake
