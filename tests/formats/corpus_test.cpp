// The real corpus (tests/corpus/README.md) is complete and readable: every accuracy sweep relies
// on it, and a missing map must fail here rather than shrink the sweep.
#include <gtest/gtest.h>

#include <cmath>

#include "probebake/resample/resample.h"
#include "test_support.h"

namespace probebake {
namespace {

TEST(Corpus, EveryMapReadsAsALatLongWithEnergy) {
  const std::vector<testing::CorpusMap> maps = testing::CorpusMaps();
  ASSERT_EQ(maps.size(), 22u);  // 18 Poly Haven maps of @pmndrs/assets, 3 of ../shared/data, sun30k
  for (const testing::CorpusMap& m : maps) {
    const EnvMap map = testing::ReadCorpusMap(m);
    EXPECT_EQ(map.layout, Layout::LatLong) << m.name;
    EXPECT_EQ(map.Width(), 2 * map.Height()) << m.name;
    const ChannelIntegral e = IntegrateSphere(map);
    for (double c : e.rgb) EXPECT_TRUE(std::isfinite(c) && c > 0.0) << m.name << " " << c;
  }
}

TEST(Corpus, TheSunMapHoldsOneTexelOfThirtyThousandNits) {
  const std::vector<testing::CorpusMap> maps = testing::CorpusMaps();
  const EnvMap sun = testing::ReadCorpusMap(maps.back());
  ASSERT_EQ(maps.back().name, "sun30k");
  ASSERT_EQ(sun.Width(), 1024);
  EXPECT_EQ(sun.faces[0].Texel(testing::kSunColumn, testing::kSunRow)[1], testing::kSunNits);
  // Its neighbours keep the courtyard's own values, far below the sun.
  EXPECT_LT(sun.faces[0].Texel(testing::kSunColumn + 1, testing::kSunRow)[1], 100.0f);
}

}  // namespace
}  // namespace probebake
