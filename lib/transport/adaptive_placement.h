#pragma once
// Adaptive probe placement: probes where the lighting needs them, from an error target.
//
// The volume is a coarse grid (ProbeSet::Grid, at least 2 probes per axis); each of its cells is
// one cell of the indirection grid, and holds one block of probes at its own subdivision level L:
// (3^L + 1)^3 probes on a lattice of spacing cell/3^L over the cell (corners included), i fastest,
// then j, then k. Level 0 is the cell's 8 corners, level 1 a 4×4×4 brick (as Unity's Adaptive
// Probe Volumes store them), level 2 a 10×10×10 block. A runtime finds the cell of a point (one
// indirection fetch: its level and its block's first probe) and blends the 8 block probes around
// the point trilinearly (BlendAdaptiveBlock).
//
// Placement, level by level from 0: every cell still refining bakes its block at level L, then
// test probes at the centres of the block's sub-cells and of their faces. A test's error is the
// RMS difference, over 14 normals (the 6 axes and the 8 diagonals), between the irradiance
// (luminance) of the block's interpolation and of the test probe itself, relative to the test
// probe's mean irradiance over those normals (the local level), less 3× the noise the two carry
// (from the probes' own estimates σ of L_0's relative noise: the interpolation's is Σ w_k² σ_k²,
// and irradiance at a normal carries 1.63 σ), so noise alone does not subdivide. A cell whose worst test error exceeds the target E, or whose
// block has probes inside geometry next to valid ones, goes to level L + 1, until the level whose
// spacing would fall below the minimum spacing.
//
// Every probe sits on a lattice of spacing cell / (2 · 3^Lmax); a probe shared by cells (a corner,
// a face) is baked once. Each round's new probes are baked as one point list in lattice order
// with the round's own seed (StreamSeed(seed, round)), so the result is the same for any thread
// count. Probes inside geometry are not relocated: they get weight 0 in the blend (as the grid
// sampler of the runtime does), and their coefficients are filled from their valid block
// neighbours (from the nearest valid probe when the block has none).
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "probebake/transport/probe_bake.h"
#include "probebake/transport/probe_set.h"

namespace probebake {

inline constexpr int kMaxAdaptiveLevel = 3;

// (3^level + 1): probes per axis of a block at `level`.
int AdaptiveBlockSide(int level);

// The levels a cell of `coarse` can go down to before its spacing falls below `minSpacing`
// (at most kMaxAdaptiveLevel; 2 when minSpacing is 0).
int AdaptiveMaxLevel(const ProbeSet& coarse, double minSpacing);

struct AdaptiveProbeSet {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  std::array<int, 3> cells{1, 1, 1};  // the indirection grid: the coarse grid's cells per axis
  int maxLevel = 0;
  std::vector<uint8_t> level;     // per cell, i fastest, then j, then k
  std::vector<uint32_t> first;    // per cell: its block's first probe in `probes`
  std::vector<BakedProbe> probes;  // the blocks, cell after cell (shared probes repeated)

  // What the placement did, for the report.
  double error = 0;            // the target E
  double worstTestError = 0;   // the largest error of a test of a cell that stopped below maxLevel
  size_t baked = 0, tests = 0;  // distinct block probes baked; test probes baked beside them
  size_t untestedAtMaxLevel = 0;  // cells at maxLevel (their blocks are not tested again)
  std::array<size_t, kMaxAdaptiveLevel + 1> cellsAtLevel{};
  uint64_t rays = 0;

  size_t CellIndex(int i, int j, int k) const { return size_t(i) + size_t(cells[0]) * (size_t(j) + size_t(cells[1]) * size_t(k)); }
  Vec3 CellSize() const;
};

// A target of error E (relative, e.g. 0.05) over `coarse`; `onProbeDone` as for BakeProbes.
AdaptiveProbeSet BakeAdaptiveProbes(const BakeWorld& world, const ProbeSet& coarse, double error, double minSpacing,
                                    const ProbeBakeSettings& settings, const std::function<void(uint64_t rays)>& onProbeDone = {});

// The blend of a block (side × side × side probes, i fastest) at block-lattice coordinates t
// (each in [0, side − 1]): trilinear over the 8 probes around t; invalid probes weigh 0 and the
// others are renormalised, unless all 8 are invalid (then their filled coefficients, plain).
ShCoeffs BlendAdaptiveBlock(const BakedProbe* block, int side, const double t[3]);

// The coefficients at p (clamped into the volume): its cell's block, blended.
ShCoeffs SampleAdaptive(const AdaptiveProbeSet& set, const Vec3& p);

// The error measure of the placement: the RMS difference of irradiance luminance over the 14
// normals, relative to `want`'s mean over them (0 when both are black).
double IrradianceRelativeError(const ShCoeffs& got, const ShCoeffs& want);

}  // namespace probebake
