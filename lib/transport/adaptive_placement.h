#pragma once
// Adaptive probe placement: probes where the lighting needs them, from an error target.
//
// The volume is a coarse grid (ProbeSet::Grid, at least 2 probes per axis). The set is a sparse
// tree of bricks over its cells. A brick at level 0 is a coarse cell's 8 corners; a brick at level
// L ≥ 1 is 4 × 4 × 4 probes (as Unity's Adaptive Probe Volumes store them), spacing cell / 3^L,
// over a cube of edge cell / 3^(L−1): level 1 covers a whole coarse cell, level 2 one ninth of it
// along each axis... A brick's probes are i fastest, then j, then k, its faces included.
// A runtime samples with one indirection fetch: the indirection grid has `subdivision` cells per
// coarse cell along each axis (the cubes of the finest level used), each naming the finest brick
// over it (its level and first probe); the brick's cube is the aligned cube of its level holding
// the cell, and the 8 brick probes around the point are blended trilinearly (BlendAdaptiveBlock).
//
// Placement, level by level from 0: every brick still refining is baked, then each of its
// sub-cells (the cubes between its probes) is tested, by default at its centre only
// (AdaptiveCriteria::tests: in the example room the centre alone placed as many bricks for the same
// error as the centre and the 8 points of the next level's lattice, with a sixth of the test probes;
// tests/bench/adaptive_frontier.cpp, README); test probes are baked with kAdaptiveTestRayFactor × the rays,
// so their own noise weighs less in every comparison. A test's error is the RMS
// difference, over 14 normals (the 6 axes and the 8 diagonals), between the irradiance
// (luminance) of the brick's interpolation and of the test probe itself, relative to the test
// probe's mean irradiance over those normals (the local level), less 3× the noise the two carry
// (from the probes' own estimates σ of L_0's relative noise, each at least the brick's pooled
// mean σ² per ray over its own rays: the interpolation's is Σ w_k² σ_k², and irradiance at a normal carries 1.63 σ), so
// noise alone does not subdivide. A sub-cell whose
// worst test exceeds the target E, or (at level 0) whose corners are partly inside geometry, or
// (AdaptiveCriteria::surfaces) that a surface passes through, becomes a brick of the next level, until the level whose spacing would fall below the
// minimum. When no brick refines any more, the face probes of each brick beside a coarser brick test that brick's face (which its own tests, inside
// its sub-cells, do not reach): the coarser sub-cell a face probe finds off by more than E refines too, and the rounds go on until none does.
//
// Seams: a brick's face probes that touch a coarser brick take that brick's interpolation there
// (coarse bricks first), so the sampled field is continuous across level changes (a trilinear
// field restricted to a face is bilinear, and bilinear again over any finer aligned lattice), as
// long as no invalid probe drops out of a blend on either side.
//
// Or (AdaptiveCriteria::transitions) each coarse cell left at level 0 that a finer brick touches
// becomes a transition: a level-1 brick that is not baked, whose probes on a finer brick are that
// brick's and the others the coarse cell's own interpolation. Also continuous, and the finer
// bricks keep every probe they baked (stitched, a lone level-1 brick keeps only its 8 inner
// ones), for the same bake but about twice the probes a runtime holds (tests/bench/adaptive_frontier.cpp, README).
//
// Every probe sits on a lattice of spacing cell / (2 · 3^Lmax); a probe shared by bricks is baked
// once. Each round's new probes are baked as one point list in lattice order with the round's own
// seed (StreamSeed(seed, round)), so the result is the same for any thread count. Probes inside
// geometry are not relocated: they get weight 0 in the blend (as the grid sampler of the runtime
// does), and their coefficients are filled from their valid brick neighbours (from the nearest
// valid probe when the brick has none).
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "probebake/transport/probe_bake.h"
#include "probebake/transport/probe_set.h"

namespace probebake {

inline constexpr int kMaxAdaptiveLevel = 3;
// A test probe's rays against a brick probe's (ProbeBakeSettings::rays).
inline constexpr int kAdaptiveTestRayFactor = 2;

// Probes per axis of a brick at `level`: 2 at level 0, 4 above.
int AdaptiveBrickSide(int level);

// The levels a cell of `coarse` can go down to before its spacing falls below `minSpacing`
// (at most kMaxAdaptiveLevel; 2 when minSpacing is 0).
int AdaptiveMaxLevel(const ProbeSet& coarse, double minSpacing);

struct AdaptiveProbeSet {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  std::array<int, 3> cells{1, 1, 1};  // the coarse grid's cells per axis
  int maxLevel = 0;                   // the finest level allowed
  int subdivision = 1;                // indirection cells per coarse cell along each axis: 3^(finest level used − 1), at least 1
  std::vector<uint8_t> level;         // per indirection cell, i fastest, then j, then k: its brick's level
  std::vector<uint32_t> first;        // per indirection cell: its brick's first probe in `probes`
  std::vector<BakedProbe> probes;     // the bricks, each once, in the order of their first probe

  // What the placement did, for the report.
  double error = 0;               // the target E
  double worstTestError = 0;      // the largest error of a test of a sub-cell that was not refined, on the final set
  size_t baked = 0;               // distinct probes the bricks hold
  size_t tests = 0;               // probes baked only as tests (not in any brick)
  size_t stitched = 0;            // face probes given a coarser brick's interpolation
  size_t transitions = 0;         // level-1 bricks of coarse cells beside finer bricks, interpolated (AdaptiveCriteria::transitions)
  size_t interpolated = 0;        // distinct probes of transition bricks not baked (cast 0)
  size_t untestedAtMaxLevel = 0;  // bricks at maxLevel (not tested again)
  // Sub-cells refined, by cause: corners partly inside geometry, a surface through it, a test off
  // by more than the target, the coarse grid's second differences (balance rounds not counted).
  size_t refinedInvalid = 0, refinedGeometry = 0, refinedError = 0, refinedCurvature = 0;
  std::array<size_t, kMaxAdaptiveLevel + 1> bricksAtLevel{};
  uint64_t rays = 0;

  std::array<int, 3> IndirectionCells() const { return {cells[0] * subdivision, cells[1] * subdivision, cells[2] * subdivision}; }
  size_t IndirectionIndex(int i, int j, int k) const;
  // Indirection cells per axis a brick at `level` covers.
  int BrickSpan(int level) const;
  Vec3 CellSize() const;  // of a coarse cell
};

// The points that test a sub-cell of a brick above the finest level.
enum class AdaptiveTestPoints : uint8_t {
  Centre,           // its centre only (the point trilinear interpolation misses most on a smooth field; never a brick probe)
  CentreAndThirds,  // its centre and points of the next level's lattice inside it: all 8 in a coarse cell, the 2 on its diagonal above
  Thirds,           // the 2 next-level lattice points on its diagonal (the next brick's probes when it refines, so never wasted)
  None,             // no test probe (only the other criteria refine)
};

// What refines a sub-cell besides its tests.
// `surfaces`: a surface through it. Off by default: in the example room it added 612 probes
// (7,110 against 6,498) for no lower error (tests/bench/adaptive_frontier.cpp, README).
// `partlyInside`: at level 0, corners partly inside geometry.
// `curvature`: at level 0, the coarse grid's own second differences along each axis at the cell's
// corners, a free estimate of the interpolation error at a cell's middle (a quarter of the
// error of interpolating a probe from its two neighbours, for a smooth field).
// `balance`: the face probes of a finer brick test the coarser brick beside it, for at most
// `balanceRounds` rounds.
// `transitions`: interpolated level-1 bricks beside finer bricks instead of stitching (above).
// `testRayFactor`: a test probe's rays against a brick probe's.
struct AdaptiveCriteria {
  bool surfaces = false;
  AdaptiveTestPoints tests = AdaptiveTestPoints::Centre;
  bool partlyInside = true;
  bool curvature = false;
  bool balance = true;
  bool transitions = false;
  int balanceRounds = 1 << 20;
  int testRayFactor = kAdaptiveTestRayFactor;
};

// A target of error E (relative, e.g. 0.05) over `coarse`; `onProbeDone` as for BakeProbes.
AdaptiveProbeSet BakeAdaptiveProbes(const BakeWorld& world, const ProbeSet& coarse, double error, double minSpacing,
                                    const ProbeBakeSettings& settings, const std::function<void(uint64_t rays)>& onProbeDone = {},
                                    const AdaptiveCriteria& criteria = {});

// The blend of a brick (side × side × side probes, i fastest) at brick-lattice coordinates t
// (each in [0, side − 1]): trilinear over the 8 probes around t; invalid probes weigh 0 and the
// others are renormalised, unless all 8 are invalid (then their filled coefficients, plain).
ShCoeffs BlendAdaptiveBlock(const BakedProbe* brick, int side, const double t[3]);

// The coefficients at p (clamped into the volume): its indirection cell's brick, blended.
ShCoeffs SampleAdaptive(const AdaptiveProbeSet& set, const Vec3& p);

// The error measure of the placement: the RMS difference of irradiance luminance over the 14
// normals, relative to `want`'s mean over them (0 when both are black).
double IrradianceRelativeError(const ShCoeffs& got, const ShCoeffs& want);

}  // namespace probebake
