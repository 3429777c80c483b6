// Correlated multi-jittered points: the three stratifications, and uniform where N is not m · n.
#include "probebake/core/multi_jitter.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace probebake {
namespace {

TEST(MultiJitter, EveryCountIsStratifiedInXInYAndOnItsGrid) {
  for (int count : {1, 2, 3, 5, 7, 16, 24, 64, 100}) {
    const int m = std::max(1, int(std::sqrt(double(count)))), n = (count + m - 1) / m;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      Rng rng(seed);
      const MultiJitter pattern(count, rng);
      std::set<int> xStrata, yStrata;
      std::set<std::pair<int, int>> cells;
      for (int s = 0; s < count; ++s) {
        const Vec2 p = pattern.Point(s, rng);
        ASSERT_GE(p.x, 0.0);
        ASSERT_LT(p.x, 1.0);
        ASSERT_GE(p.y, 0.0);
        ASSERT_LT(p.y, 1.0);
        // x in one of m · n strata, y in one of count, and where count = m · n each cell once
        EXPECT_TRUE(xStrata.insert(int(p.x * m * n)).second) << "count " << count << " seed " << seed;
        EXPECT_TRUE(yStrata.insert(int(p.y * count)).second) << "count " << count << " seed " << seed;
        if (count == m * n) {
          EXPECT_TRUE(cells.insert({int(p.x * m), int(p.y * n)}).second) << "count " << count << " seed " << seed;
        }
      }
    }
  }
}

TEST(MultiJitter, EachCoordinateIsUniformWhereTheGridIsNotFull) {
  // 5 points on a 2 × 3 grid leave one cell empty: which one must be random, or the points lean
  // (the jittered grid this replaced put 2 samples in the top half of the texel: its mean y was 1/4).
  for (int count : {2, 5, 7}) {
    double sumX = 0, sumY = 0, sumX2 = 0;
    const int patterns = 4000;
    for (int k = 0; k < patterns; ++k) {
      Rng rng(StreamSeed(7, uint64_t(k)));
      const MultiJitter pattern(count, rng);
      for (int s = 0; s < count; ++s) {
        const Vec2 p = pattern.Point(s, rng);
        sumX += p.x;
        sumY += p.y;
        sumX2 += p.x * p.x;
      }
    }
    const double points = double(patterns) * count;
    EXPECT_NEAR(sumX / points, 0.5, 0.01) << count;
    EXPECT_NEAR(sumY / points, 0.5, 0.01) << count;
    EXPECT_NEAR(sumX2 / points, 1.0 / 3.0, 0.01) << count;
  }
}

}  // namespace
}  // namespace probebake
