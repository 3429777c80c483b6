// Each convention preset, read back by its consumer's own shader formula, gives the irradiance of
// a map of bands ≤ 2 (for which 9 coefficients are exact), against brute-force integration.
// The formulas are transcribed from each engine's source; three.js's is run in Node.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "probebake/sh/convention.h"
#include "probebake/sh/projection.h"
#include "sh_test_support.h"
#include "test_support.h"

namespace probebake {
namespace {

struct Fixture {
  ShCoeffs raw;
  std::vector<Vec3> normals;
  std::vector<ShRgb> irradiance;  // brute force
};

const Fixture& BandTwoMap() {
  static const Fixture f = [] {
    Fixture x;
    std::mt19937 rng(29);
    const ShCoeffs truth = testing::RandomCoefficients(9, rng);
    const EnvMap map = testing::MapOf(Layout::LatLong, 512, 256, [&](const Vec3& d) { return EvaluateSh(truth, d); });
    x.raw = ProjectEnvMap(map, 9);
    const SolidAngleTable omega(map.layout, map.Width(), map.Height());
    std::mt19937 nrng(31);
    for (int k = 0; k < 24; ++k) x.normals.push_back(testing::RandomUnitVector(nrng));
    for (const Vec3& n : x.normals) {
      ShRgb e{0, 0, 0};
      for (int j = 0; j < map.Height(); ++j)
        for (int i = 0; i < map.Width(); ++i) {
          const Vec3 d = TexelPointToDirection(map.layout, map.Width(), map.Height(), {0, i + 0.5, j + 0.5});
          const double c = std::max(0.0, glm::dot(n, d)) * omega.At(0, i, j);
          for (int ch = 0; ch < 3; ++ch) e[ch] += c * map.faces[0].Texel(i, j)[ch];
        }
      x.irradiance.push_back(e);
    }
    return x;
  }();
  return f;
}

// Checks consumer(coefficients, n) · scale = E(n) for every normal, per channel.
void ExpectConsumerGivesIrradiance(ShConvention convention, double scale, const std::function<ShRgb(const ShCoeffs&, const Vec3&)>& consumer,
                                   double tolerance = 3e-4) {
  const Fixture& f = BandTwoMap();
  const ShCoeffs stored = ToConvention(f.raw, convention);
  for (size_t k = 0; k < f.normals.size(); ++k) {
    const ShRgb got = consumer(stored, f.normals[k]);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(got[ch] * scale, f.irradiance[k][ch], tolerance * std::abs(f.irradiance[k][ch]) + 1e-6)
          << ShConventionName(convention) << " normal " << f.normals[k] << " channel " << ch;
  }
}

ShRgb Sum(const ShCoeffs& c, const double* weights) {
  ShRgb e{0, 0, 0};
  for (int i = 0; i < 9; ++i)
    for (int ch = 0; ch < 3; ++ch) e[ch] += c.c[i][ch] * weights[i];
  return e;
}

TEST(ShConvention, RawIsTheProjection) {
  const Fixture& f = BandTwoMap();
  const ShCoeffs raw = ToConvention(f.raw, ShConvention::Raw);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(raw.c[i], f.raw.c[i]);
}

TEST(ShConvention, FilamentShader) {
  // filament/src/materials/... Irradiance_SphericalHarmonics: iblSH[0] + iblSH[1]·n.y + iblSH[2]·n.z
  // + iblSH[3]·n.x + iblSH[4]·n.y·n.x + iblSH[5]·n.y·n.z + iblSH[6]·(3n.z² − 1) + iblSH[7]·n.z·n.x
  // + iblSH[8]·(n.x² − n.y²), which is E/π (Filament multiplies by the diffuse colour, not by 1/π).
  ExpectConsumerGivesIrradiance(ShConvention::Filament, kPi, [](const ShCoeffs& c, const Vec3& n) {
    const double w[9] = {1, n.y, n.z, n.x, n.y * n.x, n.y * n.z, 3 * n.z * n.z - 1, n.z * n.x, n.x * n.x - n.y * n.y};
    return Sum(c, w);
  });
}

TEST(ShConvention, UnityShadeSH9) {
  // UnityCG.cginc SHEvalLinearL0L1 / SHEvalLinearL2 on the packed constants, with the normal in
  // Unity's frame (x mirrored): x1 = dot(unity_SHA, (n, 1)), x2 = dot(unity_SHB, n.xyzz * n.yzzx),
  // x3 = unity_SHC.rgb · (n.x² − n.y²). The result is E/π.
  ExpectConsumerGivesIrradiance(ShConvention::Unity, kPi, [](const ShCoeffs& c, const Vec3& world) {
    const auto p = UnityPackedConstants(c);
    const Vec3 n{-world.x, world.y, world.z};
    const double vb[4] = {n.x * n.y, n.y * n.z, n.z * n.z, n.z * n.x};
    const double vc = n.x * n.x - n.y * n.y;
    ShRgb e;
    for (int ch = 0; ch < 3; ++ch) {
      const auto& a = p[ch];
      const auto& b = p[3 + ch];
      e[ch] = a[0] * n.x + a[1] * n.y + a[2] * n.z + a[3] + b[0] * vb[0] + b[1] * vb[1] + b[2] * vb[2] + b[3] * vb[3] + p[6][ch] * vc;
    }
    return e;
  });
}

TEST(ShConvention, GodotLightmapProbes) {
  // Godot's lightmap probe irradiance (Ramamoorthi & Hanrahan's eq. 13 with c1 … c5) on L_i / π.
  ExpectConsumerGivesIrradiance(ShConvention::Godot, kPi, [](const ShCoeffs& c, const Vec3& n) {
    const double c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
    const double w[9] = {c4,
                         2 * c2 * n.y,
                         2 * c2 * n.z,
                         2 * c2 * n.x,
                         2 * c1 * n.x * n.y,
                         2 * c1 * n.y * n.z,
                         c3 * n.z * n.z - c5,
                         2 * c1 * n.x * n.z,
                         c1 * (n.x * n.x - n.y * n.y)};
    return Sum(c, w);
  });
}

// Babylon.js: SphericalHarmonics.preScaleForRendering multiplies each coefficient by
// SH3ylmBasisConstants (which carry the Condon–Shortley signs), and computeEnvironmentIrradiance
// sums them against (y, z, x, yx, yz, 3z² − 1, zx, x² − y²) of the normal in Babylon's
// left-handed frame, where its glTF loader puts a glTF scene x mirrored.
ShRgb BabylonIrradiance(const ShCoeffs& c, const Vec3& world) {
  const double k0 = std::sqrt(1 / (4 * kPi)), k1 = std::sqrt(3 / (4 * kPi)), k2 = std::sqrt(15 / (4 * kPi));
  const double constants[9] = {k0, -k1, k1, -k1, k2, -k2, std::sqrt(5 / (16 * kPi)), -k2, std::sqrt(15 / (16 * kPi))};
  const Vec3 n{-world.x, world.y, world.z};
  const double terms[9] = {1, n.y, n.z, n.x, n.y * n.x, n.y * n.z, 3 * n.z * n.z - 1, n.z * n.x, n.x * n.x - n.y * n.y};
  double w[9];
  for (int i = 0; i < 9; ++i) w[i] = constants[i] * terms[i];
  return Sum(c, w);
}

TEST(ShConvention, Babylon) { ExpectConsumerGivesIrradiance(ShConvention::Babylon, kPi, BabylonIrradiance); }

TEST(ShConvention, GltfExtLightsImageBased) {
  // Babylon's glTF loader reads irradianceCoefficients with SphericalHarmonics.FromArray, then
  // convertIrradianceToLambertianRadiance (÷π) before rendering as above: so E = π · that.
  ExpectConsumerGivesIrradiance(ShConvention::ExtIbl, 1.0, [](const ShCoeffs& c, const Vec3& n) {
    ShCoeffs scaled = c;
    for (int i = 0; i < 9; ++i)
      for (double& v : scaled.c[i]) v /= kPi;
    const ShRgb e = BabylonIrradiance(scaled, n);
    return ShRgb{kPi * e[0], kPi * e[1], kPi * e[2]};
  });
}

TEST(ShConvention, ThreeJsInNode) {
  const std::string three = std::string(PROBEBAKE_TEXCHECK_NODE_MODULES) + "/three";
  ASSERT_TRUE(std::filesystem::exists(three + "/src/math/SphericalHarmonics3.js"))
      << "three.js is missing: run .ci/deps (it installs three@0.187.0 into build/texcheck)";
  const Fixture& f = BandTwoMap();
  const ShCoeffs stored = ToConvention(f.raw, ShConvention::Three);
  nlohmann::json in;
  for (int i = 0; i < 9; ++i) in["sh"].push_back({stored.c[i][0], stored.c[i][1], stored.c[i][2]});
  for (const Vec3& n : f.normals) in["normals"].push_back({n.x, n.y, n.z});
  testing::TempDir dir;
  std::ofstream(dir / "in.json") << in.dump();
  const testing::CommandResult r = testing::Run("node " + testing::Quote(testing::SourcePath("tests/sh/three_irradiance.mjs")) + " " +
                                                testing::Quote(three) + " " + testing::Quote(dir / "in.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  ASSERT_EQ(out.size(), f.normals.size());
  for (size_t k = 0; k < f.normals.size(); ++k)
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(out[k][ch].get<double>(), f.irradiance[k][ch], 3e-4 * std::abs(f.irradiance[k][ch]) + 1e-5) << k << " " << ch;
}

TEST(ShConvention, SignFlipsOfConventionsMd) {
  // CS_i negates i = 1, 3, 5, 7; x mirroring negates 3, 4, 7; so ext-ibl = Â_l L_i times
  // (+, −, +, +, −, −, +, +, +) and babylon the same over π.
  ShCoeffs one;
  one.count = 16;
  for (auto& c : one.c) c = {1, 1, 1};
  const ShCoeffs e = ToConvention(one, ShConvention::ExtIbl);
  const double sign[9] = {1, -1, 1, 1, -1, -1, 1, 1, 1};
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(e.c[i][0], sign[i] * CosineLobeBand(ShBandOf(i))) << i;
  const ShCoeffs u = ToConvention(one, ShConvention::Unity);
  for (int i : {3, 4, 7}) EXPECT_LT(u.c[i][0], 0.0) << i;  // odd in x (band 3 is zero: Â_3 = 0)
}

}  // namespace
}  // namespace probebake
