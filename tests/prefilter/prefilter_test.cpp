// Roughness mip chains against the exact convolution, where importance sampling fails (a bright
// sun: fireflies), across cube edges, and the irradiance and DFG terms against brute force.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/prefilter/dfg.h"
#include "probebake/prefilter/prefilter.h"
#include "probebake/resample/resample.h"
#include "test_support.h"

namespace probebake {
namespace {

double Lum(const float* t) { return 0.2126 * t[0] + 0.7152 * t[1] + 0.0722 * t[2]; }

// Solid-angle-weighted relative RMS of luminance, and the brightest texel relative to the reference.
struct Difference {
  double rms = 0, outlier = 0;
};
Difference Compare(const EnvMap& got, const EnvMap& want) {
  const SolidAngleTable omega(Layout::Cube, want.Width(), want.Height());
  double num = 0, den = 0, worst = 0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < want.Height(); ++j)
      for (int i = 0; i < want.Width(); ++i) {
        const double a = Lum(got.faces[f].Texel(i, j)), b = Lum(want.faces[f].Texel(i, j)), w = omega.At(f, i, j);
        num += w * (a - b) * (a - b);
        den += w * b * b;
        if (b > 0) worst = std::max(worst, a / b);
      }
  return {std::sqrt(num / den), worst};
}

EnvMap ReadMap(const std::string& path) { return testing::ReadSanitizedMap(path); }

std::vector<std::pair<std::string, EnvMap>> Maps() {
  std::vector<std::pair<std::string, EnvMap>> maps = {{"courtyard", ReadMap(testing::SourcePath("examples/courtyard.exr"))}};
  if (testing::SharedAvailable())
    for (const char* n : {"studio", "sunset"}) maps.push_back({n, ReadMap(testing::SharedPath(std::string("data/") + n + ".exr"))});
  return maps;
}

TEST(Prefilter, WhiteFurnaceStaysConstantAtEveryLevel) {
  EnvMap grey = MakeEnvMap(Layout::LatLong, 128, 64);
  for (size_t t = 0; t < grey.faces[0].TexelCount(); ++t)
    for (int c = 0; c < 3; ++c) grey.faces[0].Data()[4 * t + c] = 0.75f;
  for (LobeModel model : {LobeModel::Ggx, LobeModel::Phong, LobeModel::BlinnPhong})
    for (int samples : {0, 64}) {  // the default convolution, and the importance sampler
      PrefilterOptions o;
      o.model = model;
      o.size = 32;
      o.samples = samples;
      const auto chain = PrefilterChain(grey, o);
      ASSERT_EQ(int(chain.size()), DefaultLevelCount(32));
      for (const EnvMap& level : chain)
        for (const Image& face : level.faces)
          for (size_t t = 0; t < face.TexelCount(); ++t)
            ASSERT_NEAR(face.Data()[4 * t], 0.75, 1e-4) << LobeModelName(model) << " samples " << samples;
    }
}

TEST(Prefilter, SampledLevelsAgainstTheExactConvolution) {
  // The importance sampler (--samples 256; the default convolution is prefilter_corpus_test.cpp).
  // Base 64² faces, 5 levels (r = 0, 0.25, 0.5, 0.75, 1), 256 samples per texel with filtered
  // importance sampling, against the convolution over every base texel. The first rough level is
  // the hardest: its lobe is narrow, and filtered sampling blurs it by reading coarser levels.
  for (const auto& [name, map] : Maps()) {
    PrefilterOptions o;
    o.size = 64;
    o.samples = 256;
    const auto chain = PrefilterChain(map, o);
    const auto reference = PrefilterChainReference(chain[0], o);
    for (size_t k = 1; k < chain.size(); ++k) {
      const Difference d = Compare(chain[k], reference[k]);
      std::printf("[figure] %s GGX level %zu (r = %.2f): relative RMS vs reference %.4f, brightest texel %.2fx the reference\n", name.c_str(), k,
                  LevelRoughness(int(k), int(chain.size())), d.rms, d.outlier);
      // Up to 0.099 measured (studio, r = 1: filtered sampling reads coarse pyramid levels, which
      // blurs the widest lobe a little more than the exact convolution).
      EXPECT_LT(d.rms, 0.12) << name << " level " << k;
    }
  }
}

TEST(Prefilter, FilteredImportanceSamplingCutsFireflies) {
  // sunset.exr's 6,500-nit sun and a synthetic 0.5° disc of 1e5 nits over a dim sky: without
  // filtering, the few samples that land on the sun make speckles many times the reference.
  std::vector<std::pair<std::string, EnvMap>> maps;
  EnvMap disc = MakeEnvMap(Layout::LatLong, 1024, 512);
  const Vec3 sun = glm::normalize(Vec3{0.3, 0.5, -0.8});
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 1024; ++i) {
      const Vec3 d = TexelPointToDirection(Layout::LatLong, 1024, 512, {0, i + 0.5, j + 0.5});
      float* t = disc.faces[0].Texel(i, j);
      t[0] = t[1] = t[2] = glm::dot(d, sun) > std::cos(0.5 * kPi / 180) ? 1e5f : 0.2f;
    }
  maps.push_back({"1e5-nit disc", disc});
  if (testing::SharedAvailable()) maps.push_back({"sunset", ReadMap(testing::SharedPath("data/sunset.exr"))});
  for (const auto& [name, map] : maps) {
    PrefilterOptions o;
    o.size = 64;
    o.samples = 64;
    const auto filtered = PrefilterChain(map, o);
    o.filteredImportance = false;
    const auto plain = PrefilterChain(map, o);
    const auto reference = PrefilterChainReference(filtered[0], o);
    double worstPlain = 0, worstFiltered = 0;
    for (size_t k = 1; k < filtered.size(); ++k) {
      const Difference f = Compare(filtered[k], reference[k]), p = Compare(plain[k], reference[k]);
      std::printf("[figure] %s level %zu: filtered RMS %.4f brightest %.2fx; unfiltered RMS %.4f brightest %.2fx\n", name.c_str(), k, f.rms,
                  f.outlier, p.rms, p.outlier);
      worstPlain = std::max(worstPlain, p.outlier);
      worstFiltered = std::max(worstFiltered, f.outlier);
    }
    EXPECT_LT(worstFiltered, worstPlain) << name;
    EXPECT_LT(worstFiltered, 0.5 * worstPlain) << name;
  }
}

TEST(Prefilter, EveryLevelIsContinuousAcrossCubeEdges) {
  // The mean step between the two texels on either side of a cube edge, against the mean step
  // between neighbours one texel inside the face: a seam shows as a ratio well above 1.
  const EnvMap map = ReadMap(testing::SourcePath("examples/courtyard.exr"));
  for (int samples : {0, 128}) {  // the default convolution, and the importance sampler
    PrefilterOptions o;
    o.size = 64;
    o.samples = samples;
    const auto chain = PrefilterChain(map, o);
    for (size_t k = 0; k < chain.size(); ++k) {
      const EnvMap& m = chain[k];
      const int n = m.Width();
      if (n < 4) continue;
      double across = 0, inside = 0;
      int count = 0;
      for (int f = 0; f < 6; ++f)
        for (int t = 0; t < n; ++t) {
          // The +s edge of face f: the texel at column n−1 and its neighbour across the edge.
          const Vec3 out = TexelPointToDirection(Layout::Cube, n, n, {f, n + 0.5, t + 0.5});
          const TexelPoint q = DirectionToTexelPoint(Layout::Cube, n, n, out);
          const double a = Lum(m.faces[f].Texel(n - 1, t));
          const double b = Lum(m.faces[q.face].Texel(std::clamp(int(q.x), 0, n - 1), std::clamp(int(q.y), 0, n - 1)));
          const double c = Lum(m.faces[f].Texel(n - 2, t));
          across += std::abs(a - b);
          inside += std::abs(a - c);
          ++count;
        }
      const double ratio = across / std::max(inside, 1e-30);
      std::printf("[figure] seam metric, samples %d, level %zu (%dx%d): step across edges / step inside faces = %.2f\n", samples, k, n, n, ratio);
      EXPECT_LT(ratio, 1.6) << "samples " << samples << " level " << k;
    }
  }
}

TEST(Prefilter, IrradianceThroughNineCoefficientsAgainstBruteForce) {
  for (const auto& [name, map] : Maps()) {
    const EnvMap small = Resample(map, Layout::Cube, 32, 32);
    const EnvMap sh = IrradianceCube(small, 16, IrradianceMethod::Sh9), brute = IrradianceCube(small, 16, IrradianceMethod::BruteForce);
    const Difference d = Compare(sh, brute);
    std::printf("[figure] %s irradiance map, 9 SH coefficients vs brute force: relative RMS %.4f\n", name.c_str(), d.rms);
    // The 9-coefficient truncation of the cosine lobe, largest for studio.exr's small softboxes
    // (near the directional-light worst case of the SH figures in the README).
    EXPECT_LT(d.rms, 0.1) << name;
  }
}

TEST(Prefilter, DfgTermsAgainstANumericalIntegral) {
  // A = ∫ D V (1 − Fc)(n·l) dω and B = ∫ D V Fc (n·l) dω by a midpoint rule in (cos θ_l, φ_l),
  // fine enough for these roughnesses, against the importance-sampled table entries.
  for (double r : {0.4, 0.7, 1.0})
    for (double nv : {0.15, 0.5, 0.9}) {
      const double alpha = r * r;
      const Vec3 v{std::sqrt(1 - nv * nv), 0, nv};
      double a = 0, b = 0;
      const int nt = 1500, np = 600;
      for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
          const double ct = (i + 0.5) / nt, st = std::sqrt(1 - ct * ct), phi = kTwoPi * (j + 0.5) / np;
          const Vec3 l{st * std::cos(phi), st * std::sin(phi), ct};
          const Vec3 h = glm::normalize(v + l);
          const double vh = glm::dot(v, h), fc = std::pow(1 - vh, 5);
          const double f = GgxD(h.z, alpha) * SmithVisibility(nv, ct, alpha) * ct * (1.0 / nt) * (kTwoPi / np);
          a += (1 - fc) * f;
          b += fc * f;
        }
      const Vec2 t = DfgTerms(nv, r, 4096);
      EXPECT_NEAR(t.x, a, 0.004) << "r " << r << " n.v " << nv;
      EXPECT_NEAR(t.y, b, 0.004) << "r " << r << " n.v " << nv;
    }
}

}  // namespace
}  // namespace probebake
