// The runtime's SH evaluation against lib/sh: the same basis, the same presets undone, the same
// radiance and irradiance, to 1e-12 (both are double; the runtime has its own code).
#include <gtest/gtest.h>

#include <probebake/runtime/sh.h>

#include <random>

#include "probebake/sh/coeffs.h"
#include "probebake/sh/convention.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace rt = probebake::runtime;

constexpr ShConvention kPresets[] = {ShConvention::Raw,   ShConvention::Three,   ShConvention::Filament, ShConvention::Unity,
                                     ShConvention::Godot, ShConvention::Babylon, ShConvention::ExtIbl};

Vec3 RandomShDirection(std::mt19937& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const Vec3 v(n(rng), n(rng), n(rng));
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

ShCoeffs RandomCoeffs(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(-3, 3);
  ShCoeffs sh;
  sh.count = count;
  for (int i = 0; i < count; ++i)
    for (double& v : sh.c[i]) v = u(rng);
  return sh;
}

rt::ShCoeffs ToRuntime(const ShCoeffs& sh) {
  rt::ShCoeffs r;
  r.count = sh.count;
  for (int i = 0; i < sh.count; ++i) r.c[i] = sh.c[i];
  return r;
}

TEST(RuntimeSh, BasisIsTheBakersBasis) {
  std::mt19937 rng(11);
  for (int k = 0; k < 500; ++k) {
    const Vec3 d = RandomShDirection(rng);
    double want[kMaxShCoeffs], got[rt::kMaxShCoeffs];
    EvalShBasis(d, 16, want);
    rt::ShBasis({d.x, d.y, d.z}, 16, got);
    for (int i = 0; i < 16; ++i) ASSERT_NEAR(got[i], want[i], 1e-12) << "coefficient " << i << " at " << d;
  }
  for (int l = 0; l < 4; ++l) EXPECT_DOUBLE_EQ(rt::CosineLobeBand(l), CosineLobeBand(l));
}

TEST(RuntimeSh, EveryPresetUndoneGivesTheBakersRadianceAndIrradiance) {
  std::mt19937 rng(12);
  for (ShConvention preset : kPresets)
    for (int count : {4, 9, 16}) {
      const auto convention = rt::ParseConvention(ShConventionName(preset));
      ASSERT_TRUE(convention) << ShConventionName(preset);
      EXPECT_STREQ(rt::ConventionName(*convention), ShConventionName(preset));
      const ShCoeffs raw = RandomCoeffs(rng, count);
      const rt::ShCoeffs back = rt::ToRaw(ToRuntime(ToConvention(raw, preset)), *convention);
      const int kept = rt::RecoverableCoeffs(count, *convention);
      // Band 3 is lost only where the preset multiplies by Â_3 = 0.
      const bool scaledByLobe =
          preset == ShConvention::Filament || preset == ShConvention::Unity || preset == ShConvention::Babylon || preset == ShConvention::ExtIbl;
      EXPECT_EQ(kept, scaledByLobe ? std::min(count, 9) : count) << ShConventionName(preset);
      ShCoeffs reference = raw;
      reference.count = kept;
      for (int i = 0; i < count; ++i)
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(back.c[i][ch], i < kept ? raw.c[i][ch] : 0.0, 1e-12) << ShConventionName(preset) << " " << i;
      const ShCoeffs irradiance = RadianceToIrradiance(raw);
      for (int k = 0; k < 50; ++k) {
        const Vec3 d = RandomShDirection(rng);
        const ShRgb wantL = EvaluateSh(reference, d), wantE = EvaluateSh(irradiance, d);
        const rt::Rgb gotL = rt::EvaluateRadiance(back, {d.x, d.y, d.z}), gotE = rt::EvaluateIrradiance(back, {d.x, d.y, d.z});
        for (int ch = 0; ch < 3; ++ch) {
          ASSERT_NEAR(gotL[ch], wantL[ch], 1e-12) << ShConventionName(preset) << " " << count << " at " << d;
          ASSERT_NEAR(gotE[ch], wantE[ch], 1e-12) << ShConventionName(preset) << " " << count << " at " << d;
        }
      }
    }
  EXPECT_FALSE(rt::ParseConvention("Unity"));
}

TEST(RuntimeSh, ConstantRadianceGivesPiTimesItAsIrradiance) {
  // L_0 = 2√π c for a constant radiance c: L = c everywhere and E = π c.
  rt::ShCoeffs sh;
  sh.count = 9;
  sh.c[0] = {2 * std::sqrt(kPi) * 3.0, 0, 0};
  EXPECT_NEAR(rt::EvaluateRadiance(sh, {0.3, -0.2, 0.9})[0], 3.0, 1e-12);
  EXPECT_NEAR(rt::EvaluateIrradiance(sh, {0, 1, 0})[0], kPi * 3.0, 1e-12);
}

}  // namespace
}  // namespace probebake
