// The shared surface cache (lib/transport/surface_cache.h, ProbeBakeSettings::cacheRays): exact where
// the irradiance is uniform, the same bits for any thread count and shard, and nearer a
// path-traced reference than the probes' own paths in a room lit through an opening, with a
// noise estimate that still tracks the true error.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>

#include "probebake/transport/probe_bake.h"
#include "probebake/transport/surface_cache.h"
#include "probe_accuracy.h"
#include "real_scenes.h"
#include "scene_builders.h"
#include "test_support.h"

namespace probebake {
namespace {

using testing::BakePoints;
using testing::RelativeRmsError;
using testing::ShLuminance;
using testing::SkyWorld;

TEST(SurfaceCache, FurnaceGivesTheGeometricSeriesOfBounces) {
  // A closed box that emits Le and reflects ρ everywhere: the irradiance is the same at every
  // point, so the cells' piecewise-constant irradiance has no bias, and a cached first hit's
  // Le + ρ/π (E_emitters + E_cache) must give L_0 = 2√π Le (1 − ρ^(B+1))/(1 − ρ) within its noise.
  const double le = 2.0, rho = 0.6;
  Scene scene;
  testing::AddBox(scene, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(scene, {rho, rho, rho}, {le, le, le}), true);
  for (int b : {1, 2, 3}) {
    SkyWorld w(Scene(scene), Environment(), b);
    w.world.epsilon = 1e-5;
    ProbeBakeSettings s;
    s.rays = 16384;
    s.cacheRays = 32;
    const ProbeBakeResult r = BakeProbes(w.world, {ProbeSet::Points({{0.1, -0.2, 0.3}})}, s);
    const BakedProbe& p = r.sets[0][0];
    const double want = 2 * std::sqrt(kPi) * le * (1 - std::pow(rho, b + 1)) / (1 - rho);
    std::printf("[figure] cached furnace, %d bounces: L_0 %.5f, closed form %.5f, %zu cells\n", b, p.sh.c[0][0], want, r.cacheCells);
    EXPECT_GT(r.cacheCells, 10u);
    EXPECT_NEAR(p.sh.c[0][0], want, 0.01 * want) << b;
    for (int i = 1; i < 9; ++i) EXPECT_NEAR(p.sh.c[i][1], 0.0, 0.01 * want) << b << " " << i;
  }
}

TEST(SurfaceCache, SameBitsForAnyThreadCountAndShard) {
  const SkyWorld w(testing::WindowedFlat(), Environment(testing::ReadCorpusMapNamed("shared-courtyard"), 1.0, 0.0, {0, 0, 0}));
  const ProbeSet set = ProbeSet::Points(testing::FlatProbes());
  ProbeBakeSettings s;
  s.rays = 256;
  s.cacheRays = 16;
  const ProbeBakeResult all = BakeProbes(w.world, {set}, s);
  EXPECT_GT(all.cacheCells, 0u);
  ProbeBakeResult one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = BakeProbes(w.world, {set}, s);
  }
  const ProbeBakeResult first = BakeProbeShard(w.world, {set}, s, Shard{0, 2}), second = BakeProbeShard(w.world, {set}, s, Shard{1, 2});
  EXPECT_LT(first.cacheCells, all.cacheCells);  // a shard gathers only the cells its probes see
  for (size_t k = 0; k < set.Count(); ++k) {
    const BakedProbe& shard = (k % 2 == 0 ? first : second).sets[0][k];
    for (int i = 0; i < 9; ++i)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(all.sets[0][k].sh.c[i][c], one.sets[0][k].sh.c[i][c]);
        EXPECT_EQ(all.sets[0][k].sh.c[i][c], shard.sh.c[i][c]);
      }
    EXPECT_EQ(all.sets[0][k].noise, shard.noise);
  }
}

TEST(SurfaceCache, NearerThePathTracedReferenceInARoomLitThroughAnOpening) {
  // The room of real_scenes.h under a low sun (sunrise) and under a studio's lamps, three probes,
  // four seeds at 1024 rays, against 65,536 rays traced as paths without the cache (independent
  // of the cache's bias): the cache's RMS error must be well under the paths' own, and its noise
  // estimate (the groups' spread plus the cells' variance) within 0.7–1.5× the true error of L_0.
  double estimated = 0, actual = 0;
  int n = 0;
  for (const char* name : {"sunrise", "shared-studio"}) {
    SCOPED_TRACE(name);
    const SkyWorld w(testing::WindowedFlat(), Environment(testing::ReadCorpusMapNamed(name), 1.0, 0.0, {0, 0, 0}));
    const std::vector<Vec3> all = testing::FlatProbes();
    const std::vector<Vec3> points(all.begin(), all.begin() + 3);
    ProbeBakeSettings s;
    s.rays = 65536;
    s.seed = 99;
    const auto reference = BakePoints(w.world, points, s);
    s.rays = 1024;
    double cached = 0, paths = 0;
    for (int seed = 1; seed <= 4; ++seed) {
      s.seed = uint64_t(seed);
      s.cacheRays = 0;
      const auto plain = BakePoints(w.world, points, s);
      s.cacheRays = 64;
      const auto got = BakePoints(w.world, points, s);
      for (size_t p = 0; p < points.size(); ++p, ++n) {
        cached += std::pow(RelativeRmsError(got[p].sh, reference[p].sh), 2);
        paths += std::pow(RelativeRmsError(plain[p].sh, reference[p].sh), 2);
        estimated += got[p].noise * got[p].noise;
        actual += std::pow(ShLuminance(got[p].sh.c[0]) / ShLuminance(reference[p].sh.c[0]) - 1.0, 2);
      }
    }
    cached = std::sqrt(cached / 12);
    paths = std::sqrt(paths / 12);
    std::printf("[figure] %s, room: RMS error %.4f of |L_0| with the cache, %.4f with paths alone\n", name, cached, paths);
    // 0.61 and 0.25 of the paths' error (shared-studio, sunrise) since the paths' first hits draw
    // from a lattice (probe_bake.h, FirstHitLattice); 0.58 and 0.28 before.
    EXPECT_LT(cached, 0.65 * paths);
  }
  estimated = std::sqrt(estimated / n);
  actual = std::sqrt(actual / n);
  std::printf("[figure] cached room: noise estimate %.4f against the true relative error %.4f (%.2f×)\n", estimated, actual, estimated / actual);
  EXPECT_GT(estimated, 0.7 * actual);
  EXPECT_LT(estimated, 1.5 * actual);
}

}  // namespace
}  // namespace probebake
