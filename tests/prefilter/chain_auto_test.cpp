// --size auto and --levels auto (lib/prefilter/chain_auto.h) on maps whose answer is known.
#include <gtest/gtest.h>

#include <random>

#include "probebake/prefilter/chain_auto.h"
#include "probebake/prefilter/chain_error.h"

namespace probebake {
namespace {

EnvMap Filled(int width, int height, bool noisy) {
  EnvMap m = MakeEnvMap(Layout::LatLong, width, height);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      float* t = m.faces[0].Texel(i, j);
      const float v = noisy ? u(rng) : 1.0f;
      t[0] = t[1] = t[2] = v;
      t[3] = 1.0f;
    }
  return m;
}

TEST(ChainAuto, AConstantMapNeedsTheSmallestSizeAndTwoLevels) {
  const EnvMap grey = Filled(256, 128, false);
  const ChainSizeChoice size = AutoChainSize(grey, 0.01);
  EXPECT_EQ(size.resolution, 64);  // a lat-long's width / 4
  EXPECT_EQ(size.size, 8);
  EXPECT_LE(size.error, 0.01);
  PrefilterOptions o;
  o.size = 32;
  const ChainLevelsChoice levels = AutoChainLevels(grey, o, 0.01);
  EXPECT_EQ(levels.levels, 2);
  EXPECT_LE(levels.error, 0.01);
}

TEST(ChainAuto, FineDetailKeepsTheMapsOwnSizeAndMoreLevels) {
  const EnvMap noise = Filled(256, 128, true);
  const ChainSizeChoice size = AutoChainSize(noise, 0.01);
  EXPECT_EQ(size.size, 64);  // no coarser face holds texel noise within 1%
  PrefilterOptions o;
  o.size = 32;
  const ChainLevelsChoice strict = AutoChainLevels(noise, o, 1e-4), loose = AutoChainLevels(noise, o, 0.5);
  EXPECT_GT(strict.levels, loose.levels);
  EXPECT_EQ(strict.levels, DefaultLevelCount(32));  // none fewer is within 1e-4
  EXPECT_LE(loose.error, 0.5);
}

}  // namespace
}  // namespace probebake
