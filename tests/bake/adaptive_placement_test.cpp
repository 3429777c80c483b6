// Adaptive probe placement (lib/transport/adaptive_placement.h) on small analytic scenes.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cstring>
#include <vector>

#include "probebake/transport/adaptive_placement.h"
#include "probebake/core/error.h"
#include "scene_builders.h"
#include "probebake/trace/ray_tracer.h"

namespace probebake {
namespace {

using testing::AddMaterial;
using testing::AddQuad;

struct Lit {
  Scene scene;
  Environment sky{Vec3{1.0, 1.2, 1.5}, {0, 0, 0}};
  std::vector<BakeLight> lights;

  AdaptiveProbeSet Bake(const ProbeSet& coarse, double error, double minSpacing, int rays = 256, const AdaptiveCriteria& criteria = {}) const {
    const RayTracer tracer(scene);
    BakeWorld w;
    w.tracer = &tracer;
    w.environment = &sky;
    w.lights = lights;
    w.epsilon = 1e-5;
    ProbeBakeSettings s;
    s.rays = rays;
    return BakeAdaptiveProbes(w, coarse, error, minSpacing, s, {}, criteria);
  }
};

// A black ground at y = 0 under a dim sky and a sun of 20 lux straight down, and high above
// (y = 20) a black sheet over x < 0 only: the probes at x < 0 are in its shadow, those at x > 0
// in the sun, a step at x = 0. Away from it the lighting changes slowly (the sky a shadowed probe
// sees, past the sheet's edge, grows smoothly with its distance from the edge).
Lit HalfShadowed() {
  Lit lit;
  lit.sky = Environment(Vec3{0.3, 0.3, 0.3}, {0, 0, 0});
  const int black = AddMaterial(lit.scene, {0, 0, 0}, {0, 0, 0}, true);
  AddQuad(lit.scene, {-200, 0, 200}, {200, 0, 200}, {200, 0, -200}, {-200, 0, -200}, black);
  AddQuad(lit.scene, {-200, 20, -200}, {0, 20, -200}, {0, 20, 200}, {-200, 20, 200}, black);
  BakeLight sun;
  sun.light.type = LightType::Directional;
  sun.light.intensity = 20.0;
  sun.light.direction = {0, -1, 0};
  lit.lights.push_back(sun);
  return lit;
}

// The sampled field has no step across each plane x = const of `planes` (where bricks of
// different levels, or a brick and a coarse cell, meet), at a few points of the strip on it.
void ExpectAdaptiveFieldContinuousAcrossX(const AdaptiveProbeSet& a, const std::vector<double>& planes) {
  for (double x : planes)
    for (double y : {1.1, 1.27, 1.43})
      for (double z : {-0.4, 0.05, 0.33}) {
        const ShCoeffs left = SampleAdaptive(a, {x - 1e-7, y, z}), right = SampleAdaptive(a, {x + 1e-7, y, z});
        for (int i = 0; i < left.count; ++i)
          for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(left.c[i][ch], right.c[i][ch], 1e-5 * (1 + std::abs(left.c[0][ch]))) << x << " " << y << " " << z;
      }
}

TEST(AdaptivePlacement, ConstantLightingNeedsOnlyTheCoarseGrid) {
  // Nothing but a small quad far below: every probe sees the same sky, exactly (a clear view is
  // the sky's own projection), so every test matches its interpolation and no cell refines.
  Lit lit;
  AddQuad(lit.scene, {-1, -500, 1}, {1, -500, 1}, {1, -500, -1}, {-1, -500, -1}, AddMaterial(lit.scene, {0.5, 0.5, 0.5}));
  const ProbeSet coarse = ProbeSet::Grid({-2, 0, -2}, {2, 2, 2}, {3, 2, 3});
  const AdaptiveProbeSet a = lit.Bake(coarse, 0.02, 0.0);
  EXPECT_EQ(a.maxLevel, 2);
  EXPECT_EQ(a.bricksAtLevel[0], 4u);
  EXPECT_EQ(a.subdivision, 1);
  EXPECT_EQ(a.probes.size(), 4u * 8u);
  EXPECT_EQ(a.baked, coarse.Count());
  EXPECT_GT(a.tests, 0u);
  EXPECT_LE(a.worstTestError, 0.02);
}

TEST(AdaptivePlacement, ASurfaceThroughACellRefinesItDownToTheSubCellItCrosses) {
  // A 0.2 m double-sided grey square at (1, 1, 1), the middle of the coarse cell [0, 2]³, under a
  // plain sky; the target is loose (0.5) so that only the surface refines: the cell goes to level 1
  // and, of its 27 sub-cells, only the middle one (holding the square) to level 2.
  Lit lit;
  const int grey = AddMaterial(lit.scene, {0.5, 0.5, 0.5}, {0, 0, 0}, true);
  AddQuad(lit.scene, {0.9, 1, 1.1}, {1.1, 1, 1.1}, {1.1, 1, 0.9}, {0.9, 1, 0.9}, grey);
  const ProbeSet coarse = ProbeSet::Grid({-2, 0, -2}, {2, 2, 2}, {3, 2, 3});
  const AdaptiveProbeSet a = lit.Bake(coarse, 0.5, 0.0, 256, AdaptiveCriteria{true, AdaptiveTestPoints::CentreAndThirds});
  ASSERT_EQ(a.maxLevel, 2);
  ASSERT_EQ(a.subdivision, 3);
  EXPECT_EQ(a.refinedGeometry, 2u);
  EXPECT_EQ(a.refinedError, 0u);
  EXPECT_EQ(a.refinedInvalid, 0u);
  const auto n = a.IndirectionCells();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int level = a.level[a.IndirectionIndex(i, j, k)];
        if (i == 4 && j == 1 && k == 4) EXPECT_EQ(level, 2);  // [0.67, 1.33]³, holding the square
        else if (i >= 3 && k >= 3) EXPECT_EQ(level, 1) << i << " " << j << " " << k;
        else EXPECT_EQ(level, 0) << i << " " << j << " " << k;
      }
  // The level-0 cell's tests at its thirds are the level-1 brick's inner probes: baked with the
  // test rays, the faces with the brick's.
  size_t testRays = 0, brickRays = 0;
  for (const BakedProbe& p : a.probes) {
    testRays += p.rays == 256 * kAdaptiveTestRayFactor;
    brickRays += p.rays == 256;
  }
  EXPECT_GT(testRays, 0u);
  EXPECT_GT(brickRays, testRays);
}

TEST(AdaptivePlacement, AShadowEdgeIsSubdividedAlongItAndNotElsewhere) {
  const Lit lit = HalfShadowed();
  // Cells of 1 m along x from −4 to 4, one layer 1.0–1.5 m high; one level of subdivision. Each
  // choice of test points, and the coarse grid's second differences without any test probe.
  const ProbeSet coarse = ProbeSet::Grid({-4, 1.0, -0.5}, {4, 1.5, 0.5}, {9, 2, 2});
  AdaptiveCriteria curvatureOnly;
  curvatureOnly.tests = AdaptiveTestPoints::None;
  curvatureOnly.curvature = true;
  const std::vector<std::pair<const char*, AdaptiveCriteria>> choices = {{"centre and thirds", {false, AdaptiveTestPoints::CentreAndThirds}},
                                                                         {"thirds", {false, AdaptiveTestPoints::Thirds}},
                                                                         {"centre", {false, AdaptiveTestPoints::Centre}},
                                                                         {"curvature, no tests", curvatureOnly}};
  for (const auto& [name, criteria] : choices) {
    const AdaptiveProbeSet a = lit.Bake(coarse, 0.05, 0.15, 256, criteria);
    ASSERT_EQ(a.maxLevel, 1);
    std::string levels;
    for (int i = 0; i < 8; ++i) levels += char('0' + a.level[a.IndirectionIndex(i, 0, 0)]);
    std::printf("[figure] half-shadowed strip, %s: cell levels along x from -4 m: %s (%zu probes baked, %zu tests)\n", name, levels.c_str(), a.baked,
                a.tests);
    // The cell holding the step refines (the corners at x = 0 lie on the sheet's edge: in the sun or
    // not, the step is in cell [−1, 0] or [0, 1]) ...
    EXPECT_EQ(std::max(a.level[a.IndirectionIndex(3, 0, 0)], a.level[a.IndirectionIndex(4, 0, 0)]), 1) << name << " " << levels;
    // ... and those 2 m or more away from it (under the roof, in the open) do not.
    for (int i : {0, 1, 6, 7}) EXPECT_EQ(a.level[a.IndirectionIndex(i, 0, 0)], 0) << name << " " << i << " " << levels;
    EXPECT_LE(a.worstTestError, 0.05) << name;
    if (criteria.curvature) {
      EXPECT_EQ(a.tests, 0u) << name;
      EXPECT_GT(a.refinedCurvature, 0u) << name;
      EXPECT_EQ(a.refinedError, 0u) << name;
    } else {
      EXPECT_GT(a.tests, 0u) << name;
      EXPECT_GT(a.refinedError, 0u) << name;
      EXPECT_EQ(a.refinedCurvature, 0u) << name;
    }
  }
}

TEST(AdaptivePlacement, OnlyThePartOfACellAtTheEdgeGoesFiner) {
  // Cells of 3 m along x; at level 1 the middle cell's sub-cells are 1 m wide, and only the middle
  // column (x in [−0.5, 0.5], holding the step) becomes level-2 bricks.
  const Lit lit = HalfShadowed();
  const ProbeSet coarse = ProbeSet::Grid({-4.5, 1.0, -0.5}, {4.5, 1.5, 0.5}, {4, 2, 2});
  const AdaptiveProbeSet a = lit.Bake(coarse, 0.05, 0.05);
  ASSERT_EQ(a.maxLevel, 2);
  ASSERT_EQ(a.subdivision, 3);
  const auto n = a.IndirectionCells();
  std::string levels;
  for (int i = 0; i < n[0]; ++i) levels += char('0' + a.level[a.IndirectionIndex(i, 1, 1)]);
  std::printf(
      "[figure] half-shadowed strip, indirection levels along x from -4.5 m (1 m each): %s; bricks at levels 0..2: %zu %zu %zu, "
      "%zu probes in bricks, %zu tests, %zu stitched\n",
      levels.c_str(), a.bricksAtLevel[0], a.bricksAtLevel[1], a.bricksAtLevel[2], a.baked, a.tests, a.stitched);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int level = a.level[a.IndirectionIndex(i, j, k)];
        if (i == 4) EXPECT_EQ(level, 2) << i << " " << j << " " << k << " " << levels;               // x in [−0.5, 0.5]
        else if (i < 3 || i > 5) EXPECT_EQ(level, 0) << i << " " << j << " " << k << " " << levels;  // 1.5 m or more away
        else EXPECT_EQ(level, 1) << i << " " << j << " " << k << " " << levels;
      }
  EXPECT_GT(a.stitched, 0u);  // the level-2 bricks' faces beside the level-1 brick
  EXPECT_LE(a.worstTestError, 0.05 + 1e-9);
  // The field is continuous where a level-2 brick meets the level-1 brick (x = ±0.5) and where
  // the level-1 brick meets a level-0 cell (x = ±1.5).
  ExpectAdaptiveFieldContinuousAcrossX(a, {-1.5, -0.5, 0.5, 1.5});
}

TEST(AdaptivePlacement, TransitionBricksKeepTheRefinedCellsProbesAndTheFieldContinuous) {
  // The half-shadowed strip of 1 m cells with AdaptiveCriteria::transitions: the cells beside the
  // refined one become interpolated level-1 bricks (nothing baked for them), nothing is stitched,
  // every probe of the refined bricks is its own bake, the field is continuous at every cell
  // boundary, and the cells 2 m or more from the step stay at level 0.
  const Lit lit = HalfShadowed();
  const ProbeSet coarse = ProbeSet::Grid({-4, 1.0, -0.5}, {4, 1.5, 0.5}, {9, 2, 2});
  AdaptiveCriteria criteria;
  criteria.transitions = true;
  const AdaptiveProbeSet a = lit.Bake(coarse, 0.05, 0.15, 256, criteria);
  const AdaptiveProbeSet stitched = lit.Bake(coarse, 0.05, 0.15, 256);
  ASSERT_EQ(a.maxLevel, 1);
  EXPECT_EQ(a.stitched, 0u);
  EXPECT_GT(stitched.stitched, 0u);
  EXPECT_GT(a.transitions, 0u);
  EXPECT_EQ(a.baked, stitched.baked);  // the same cells refine: transitions bake nothing
  EXPECT_EQ(a.rays, stitched.rays);
  std::string levels;
  for (int i = 0; i < 8; ++i) levels += char('0' + a.level[a.IndirectionIndex(i, 0, 0)]);
  for (int i : {0, 1, 6, 7}) EXPECT_EQ(a.level[a.IndirectionIndex(i, 0, 0)], 0) << i << " " << levels;
  size_t interpolated = 0;
  for (const BakedProbe& p : a.probes) interpolated += p.cast == 0;
  EXPECT_GT(interpolated, 0u);
  EXPECT_GE(interpolated, a.interpolated);  // bricks repeat the probes of the faces they share
  // The cells the placement refined (those the stitched set has at level 1) hold only baked probes.
  for (int i = 0; i < 8; ++i) {
    const size_t c = a.IndirectionIndex(i, 0, 0);
    if (stitched.level[c] != 1) continue;
    ASSERT_EQ(a.level[c], 1);
    for (int q = 0; q < 64; ++q) EXPECT_GT(a.probes[a.first[c] + q].cast, 0u) << i << " " << q;
  }
  ExpectAdaptiveFieldContinuousAcrossX(a, {-3, -2, -1, 0, 1, 2, 3});  // every cell boundary
}

TEST(AdaptivePlacement, SameBytesForAnyThreadCount) {
  const Lit lit = HalfShadowed();
  const ProbeSet coarse = ProbeSet::Grid({-2, 1.0, -0.5}, {2, 1.5, 0.5}, {5, 2, 2});
  AdaptiveCriteria transitions;
  transitions.transitions = true;
  for (const AdaptiveCriteria& criteria : {AdaptiveCriteria{}, transitions}) {
    auto bake = [&](int threads) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      return lit.Bake(coarse, 0.05, 0.15, 64, criteria);
    };
    const AdaptiveProbeSet one = bake(1), two = bake(2);
    ASSERT_EQ(one.probes.size(), two.probes.size());
    EXPECT_EQ(one.level, two.level);
    EXPECT_EQ(one.first, two.first);
    for (size_t p = 0; p < one.probes.size(); ++p) {
      // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison): the same bits is the claim
      EXPECT_EQ(std::memcmp(one.probes[p].sh.c.data(), two.probes[p].sh.c.data(), sizeof(one.probes[p].sh.c)), 0) << p;
      EXPECT_EQ(one.probes[p].position, two.probes[p].position) << p;
    }
  }
}

TEST(AdaptivePlacement, SamplingReturnsTheBlockProbesAtTheirPositionsAndBlendsBetween) {
  const Lit lit = HalfShadowed();
  const ProbeSet coarse = ProbeSet::Grid({-2, 1.0, -0.5}, {2, 1.5, 0.5}, {5, 2, 2});
  const AdaptiveProbeSet a = lit.Bake(coarse, 0.05, 0.15, 64);
  ASSERT_GT(a.bricksAtLevel[1], 0u);
  for (size_t c = 0; c < a.level.size(); ++c) {
    const int side = AdaptiveBrickSide(a.level[c]);
    const BakedProbe* block = a.probes.data() + a.first[c];
    // A probe inside the cell's block (not on a face another block shares) comes back exactly.
    for (size_t q = 0; q < size_t(side) * side * side; ++q) {
      const int i = int(q % side), j = int(q / side % side), k = int(q / (size_t(side) * side));
      const bool interior = i > 0 && j > 0 && k > 0 && i < side - 1 && j < side - 1 && k < side - 1;
      if (!interior || !block[q].valid) continue;
      const ShCoeffs got = SampleAdaptive(a, block[q].position);
      for (int n = 0; n < got.count; ++n)
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got.c[n][ch], block[q].sh.c[n][ch], 1e-9 * (1 + std::abs(block[q].sh.c[n][ch]))) << c << " " << q;
    }
  }
  // Half way between two neighbours of a level-0 cell: their mean.
  for (size_t c = 0; c < a.level.size(); ++c) {
    if (a.level[c] != 0) continue;
    const BakedProbe* block = a.probes.data() + a.first[c];
    if (!block[0].valid || !block[1].valid) continue;
    const ShCoeffs got = SampleAdaptive(a, 0.5 * (block[0].position + block[1].position));
    EXPECT_NEAR(got.c[0][1], 0.5 * (block[0].sh.c[0][1] + block[1].sh.c[0][1]), 1e-9);
    return;
  }
  ADD_FAILURE() << "no level-0 cell with two valid probes";
}

TEST(AdaptivePlacement, RefusesWhatItCannotPlace) {
  const Lit lit = HalfShadowed();
  EXPECT_THROW(lit.Bake(ProbeSet::Grid({0, 1, 0}, {1, 1, 1}, {2, 1, 2}), 0.05, 0), UsageError);
  EXPECT_THROW(lit.Bake(ProbeSet::Points({{0, 1, 0}}), 0.05, 0), UsageError);
  EXPECT_THROW(lit.Bake(ProbeSet::Grid({0, 1, 0}, {1, 2, 1}, {2, 2, 2}), 0.0, 0), UsageError);
}

TEST(AdaptivePlacement, IrradianceErrorIsRelativeToTheWantedLevel) {
  ShCoeffs want, got;
  want.c[0] = {1, 1, 1};
  got.c[0] = {1.1, 1.1, 1.1};
  EXPECT_NEAR(IrradianceRelativeError(got, want), 0.1, 1e-12);
  EXPECT_EQ(IrradianceRelativeError(want, want), 0.0);
  EXPECT_EQ(IrradianceRelativeError(ShCoeffs{}, ShCoeffs{}), 0.0);
}

}  // namespace
}  // namespace probebake
