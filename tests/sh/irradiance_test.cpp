// Irradiance from 9 coefficients against brute-force cosine integration of real maps, and the
// rotation of coefficients against projection of the rotated map.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/resample/resample.h"
#include "probebake/sh/projection.h"
#include "probebake/sh/rotation.h"
#include "sh_test_support.h"
#include "test_support.h"

namespace probebake {
namespace {

// E(n) = Σ_T L_T max(0, n·d_T) Ω_T over every texel: the brute-force reference.
class BruteForceIrradiance {
 public:
  explicit BruteForceIrradiance(const EnvMap& map) {
    const SolidAngleTable omega(map.layout, map.Width(), map.Height());
    for (int face = 0; face < map.FaceCount(); ++face)
      for (int j = 0; j < map.Height(); ++j)
        for (int i = 0; i < map.Width(); ++i) {
          const float* t = map.faces[face].Texel(i, j);
          const double w = omega.At(face, i, j);
          texels_.push_back({TexelPointToDirection(map.layout, map.Width(), map.Height(), {face, i + 0.5, j + 0.5}), {w * t[0], w * t[1], w * t[2]}});
        }
  }
  ShRgb At(const Vec3& n) const {
    ShRgb e{0, 0, 0};
    for (const Texel& t : texels_) {
      const double c = glm::dot(n, t.direction);
      if (c <= 0) continue;
      for (int ch = 0; ch < 3; ++ch) e[ch] += c * t.weighted[ch];
    }
    return e;
  }

 private:
  struct Texel {
    Vec3 direction;
    ShRgb weighted;  // L Ω
  };
  std::vector<Texel> texels_;
};

std::vector<std::string> RealMaps() {
  std::vector<std::string> files = {testing::SourcePath("examples/courtyard.exr")};
  if (testing::SharedAvailable())
    for (const char* name : {"studio.exr", "sunset.exr"}) files.push_back(testing::SharedPath("data/" + std::string(name)));
  return files;
}

std::vector<Vec3> FibonacciNormals(int n) {
  std::vector<Vec3> out;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
    out.push_back({r * std::cos(golden * k), r * std::sin(golden * k), z});
  }
  return out;
}

double Lum(const ShRgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

TEST(ShIrradiance, ExactForAMapOfBandTwo) {
  // Irradiance is the map convolved with the clamped cosine; for a map of bands ≤ 2 the 9
  // coefficients carry all of it, so the SH irradiance equals the brute force up to the brute
  // force's own quadrature error (the kink of max(0, n·d) across texels, ~1e-4 at 512×256).
  std::mt19937 rng(23);
  const ShCoeffs f = testing::RandomCoefficients(9, rng);
  const EnvMap map = testing::MapOf(Layout::LatLong, 512, 256, [&](const Vec3& d) { return EvaluateSh(f, d); });
  const ShCoeffs irradiance = RadianceToIrradiance(ProjectEnvMap(map, 9));
  const BruteForceIrradiance bruteForce(map);
  for (const Vec3& n : FibonacciNormals(64)) {
    const ShRgb ref = bruteForce.At(n), sh = EvaluateSh(irradiance, n);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sh[c], ref[c], 2e-4 * std::abs(irradiance.c[0][c])) << n;
  }
}

TEST(ShIrradiance, NineCoefficientsAgainstBruteForceOnRealMaps) {
  // Ramamoorthi & Hanrahan 2001 bound the error of 9-coefficient irradiance by 9% for any
  // lighting and report about 1% on average on real light probes, normalised by the irradiance the
  // map's whole flux Φ = ∫ L dω would give from one direction head-on. The bound: the error is
  // ∫ L(d) k(n·d) dω with k the clamped cosine minus its 3-band truncation, so |error| ≤ max|k| Φ,
  // and max|k| = 3/32 (at the terminator, t = 0), reached by a single directional light. Measured
  // here on luminance over 256 normals of a spherical Fibonacci set, with that normalisation and
  // with the irradiance at each normal (harsher: the dark directions of a map with a black floor
  // blow it up). The maps are resampled to half size (512×256) to keep the brute force quick; the
  // SH and the brute force see the same map.
  double maxK = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double t = -1.0 + k / 10000.0;
    double truncated = 0;
    for (int l = 0; l <= 2; ++l) truncated += CosineLobeBand(l) * (2 * l + 1) / kFourPi * LegendreP(l, t);
    maxK = std::max(maxK, std::abs(std::max(0.0, t) - truncated));
  }
  EXPECT_NEAR(maxK, 3.0 / 32.0, 1e-9);
  for (const std::string& file : RealMaps()) {
    LoadedEnvMap loaded = ReadEnvMap(file, {});
    for (Image& face : loaded.map.faces) ReplaceBadTexels(face);
    const EnvMap map = Resample(loaded.map, Layout::LatLong, 512, 256);
    const ShCoeffs radiance = ProjectEnvMap(map, 9);
    const ShCoeffs irradiance = RadianceToIrradiance(radiance);
    const double flux = Lum(radiance.c[0]) * 2.0 * std::sqrt(kPi);  // Φ = ∫ L dω = 2√π L_0
    const BruteForceIrradiance bruteForce(map);
    const std::vector<Vec3> normals = FibonacciNormals(256);
    double meanErr = 0, maxErr = 0, meanRel = 0, maxRel = 0;
    for (const Vec3& n : normals) {
      const double ref = Lum(bruteForce.At(n)), e = std::abs(Lum(EvaluateSh(irradiance, n)) - ref);
      meanErr += e / flux / normals.size();
      maxErr = std::max(maxErr, e / flux);
      meanRel += e / ref / normals.size();
      maxRel = std::max(maxRel, e / ref);
    }
    std::printf(
        "[figure] %s: 9-coefficient irradiance vs brute force, 256 normals: error / flux (R&H): mean %.2f%%, max %.2f%%; "
        "error / irradiance at the normal: mean %.2f%%, max %.2f%%\n",
        std::filesystem::path(file).filename().c_str(), 100 * meanErr, 100 * maxErr, 100 * meanRel, 100 * maxRel);
    EXPECT_LT(maxErr, maxK) << file;
    EXPECT_LT(meanErr, maxK / 3) << file;  // R&H's 3% average bound
  }
}

TEST(ShRotation, RotatedCoefficientsEqualTheProjectionOfTheRotatedMap) {
  std::mt19937 rng(17);
  for (int count : {4, 9, 16}) {
    const ShCoeffs f = testing::RandomCoefficients(count, rng);
    const Mat3 r = RotationFromYawPitchRoll(37.0, -61.0, 113.0);
    // g(d) = f(Rᵀ d), sampled at the texel centres of a lat-long map and projected.
    const EnvMap rotated = testing::MapOf(Layout::LatLong, 512, 256, [&](const Vec3& d) { return EvaluateSh(f, glm::transpose(r) * d); });
    const ShCoeffs want = ProjectEnvMap(rotated, count);
    const ShCoeffs got = RotateSh(f, r);
    for (int i = 0; i < count; ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got.c[i][c], want.c[i][c], 1e-6 * std::abs(f.c[0][c])) << count << " " << i;
  }
}

TEST(ShRotation, RotationIsOrthogonalAndComposes) {
  std::mt19937 rng(19);
  const ShCoeffs f = testing::RandomCoefficients(16, rng);
  const Mat3 a = RotationFromYawPitchRoll(10, 20, 30), b = RotationFromYawPitchRoll(-50, 5, 80);
  const ShCoeffs ab = RotateSh(RotateSh(f, b), a), direct = RotateSh(f, a * b);
  const ShCoeffs back = RotateSh(RotateSh(f, a), glm::transpose(a));
  double norm0 = 0, norm1 = 0;
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(ab.c[i][c], direct.c[i][c], 1e-12);
      EXPECT_NEAR(back.c[i][c], f.c[i][c], 1e-12);
      norm0 += f.c[i][c] * f.c[i][c];
      norm1 += RotateSh(f, a).c[i][c] * RotateSh(f, a).c[i][c];
    }
  EXPECT_NEAR(norm0, norm1, 1e-12 * norm0);
  // Yaw turns +X towards −Z (counter-clockwise seen from +Y): a lobe at +X moves to −Z.
  const Vec3 moved = RotationFromYawPitchRoll(90, 0, 0) * Vec3{1, 0, 0};
  EXPECT_NEAR(moved.z, -1.0, 1e-12);
}

}  // namespace
}  // namespace probebake
