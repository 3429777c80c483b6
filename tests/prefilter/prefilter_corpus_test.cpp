// The default roughness chain (the convolution over the texel hierarchy, lobe_convolution.h)
// against the exact convolution over every base texel, on the whole real corpus, for every lobe
// model; its independence from the thread count; and no speckles from a bright sun.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <cstring>

#include "probebake/prefilter/chain_error.h"
#include "probebake/prefilter/prefilter.h"
#include "test_support.h"

namespace probebake {
namespace {

// The bound for the default chain: every level within 1% relative RMS (chain_error.h).
constexpr double kDefaultChainBound = 0.01;

TEST(PrefilterCorpus, EveryDefaultLevelWithinOnePercentOfTheExactConvolution) {
  // Base 64² (5 levels, r = 0.25 … 1), default options, every corpus map including the one-texel
  // 30,000-nit sun.
  double worst = 0;
  for (const testing::CorpusMap& m : testing::CorpusMaps()) {
    const EnvMap map = testing::ReadCorpusMap(m);
    PrefilterOptions o;
    o.size = 64;
    const auto chain = PrefilterChain(map, o);
    const auto reference = PrefilterChainReference(chain[0], o);
    ASSERT_EQ(chain.size(), reference.size());
    std::printf("[figure] %-24s GGX 64², relative RMS per level:", m.name.c_str());
    for (size_t k = 1; k < chain.size(); ++k) {
      const double e = RelativeRmsDifference(chain[k], reference[k]);
      std::printf(" %.4f", e);
      worst = std::max(worst, e);
      EXPECT_LT(e, kDefaultChainBound) << m.name << " level " << k;
    }
    std::printf("\n");
  }
  std::printf("[figure] worst level over the corpus: %.4f\n", worst);
}

TEST(PrefilterCorpus, PhongAndBlinnPhongThroughTheSameConvolution) {
  // The same machinery for the exponent lobes, on three maps with the hardest sources.
  for (const testing::CorpusMap& m : testing::CorpusMaps()) {
    if (m.name != "sun30k" && m.name != "shared-studio" && m.name != "shared-sunset") continue;
    const EnvMap map = testing::ReadCorpusMap(m);
    for (LobeModel model : {LobeModel::Phong, LobeModel::BlinnPhong}) {
      PrefilterOptions o;
      o.model = model;
      o.size = 32;
      const auto chain = PrefilterChain(map, o);
      const auto reference = PrefilterChainReference(chain[0], o);
      for (size_t k = 1; k < chain.size(); ++k) {
        const double e = RelativeRmsDifference(chain[k], reference[k]);
        std::printf("[figure] %s %s level %zu: relative RMS %.4f\n", m.name.c_str(), LobeModelName(model), k, e);
        EXPECT_LT(e, kDefaultChainBound) << m.name << " " << LobeModelName(model) << " level " << k;
      }
    }
  }
}

TEST(PrefilterCorpus, SameBytesForAnyThreadCount) {
  const auto corpus = testing::CorpusMaps();
  const EnvMap map = testing::ReadCorpusMap(corpus.back());  // sun30k
  ASSERT_EQ(corpus.back().name, "sun30k");
  PrefilterOptions o;
  o.size = 32;
  std::vector<std::vector<EnvMap>> chains;
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    chains.push_back(PrefilterChain(map, o));
  }
  ASSERT_EQ(chains[0].size(), chains[1].size());
  for (size_t k = 0; k < chains[0].size(); ++k)
    for (int f = 0; f < 6; ++f) {
      const Image &a = chains[0][k].faces[f], &b = chains[1][k].faces[f];
      ASSERT_EQ(a.TexelCount(), b.TexelCount());
      EXPECT_EQ(std::memcmp(a.Data(), b.Data(), a.TexelCount() * 4 * sizeof(float)), 0) << "level " << k << " face " << f;
    }
}

TEST(PrefilterCorpus, NoSpecklesAroundASun) {
  // The brightest texel of every level relative to the exact convolution: the importance sampler
  // without filtering reaches tens to hundreds of times the reference here (prefilter_test.cpp).
  const auto corpus = testing::CorpusMaps();
  const EnvMap map = testing::ReadCorpusMap(corpus.back());  // sun30k
  PrefilterOptions o;
  o.size = 64;
  const auto chain = PrefilterChain(map, o);
  const auto reference = PrefilterChainReference(chain[0], o);
  for (size_t k = 1; k < chain.size(); ++k) {
    double brightest = 0;
    for (int f = 0; f < 6; ++f)
      for (size_t t = 0; t < chain[k].faces[f].TexelCount(); ++t)
        for (int c = 0; c < 3; ++c) {
          const double want = reference[k].faces[f].Data()[4 * t + c];
          if (want > 0) brightest = std::max(brightest, chain[k].faces[f].Data()[4 * t + c] / want);
        }
    std::printf("[figure] sun30k level %zu: brightest texel %.4fx the reference\n", k, brightest);
    EXPECT_LT(brightest, 1.05) << "level " << k;
  }
}

}  // namespace
}  // namespace probebake
