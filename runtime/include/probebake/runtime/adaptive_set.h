#pragma once
// An adaptive probe set (`probes --adaptive`, probebake-probes(5) "Adaptive sets"): an
// indirection grid of cells over the box [min, max], each cell at its own subdivision level L and
// holding one block of (3^L + 1)^3 probes over the cell, spacing cell / 3^L, corners included,
// i fastest, then j, then k (a level-1 block is a 4 × 4 × 4 brick). Sampling a point p: p is
// clamped into the box, its cell's entry read (one indirection fetch: the level and the block's
// first probe), and the 8 block probes around p blended trilinearly; invalid probes get weight 0
// and the valid ones are renormalised, unless all 8 are invalid (then their filled coefficients
// with the plain weights) — the grid rule of probe_file.h, inside the block.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "probebake/runtime/sh.h"

namespace probebake::runtime {

inline constexpr int kMaxAdaptiveLevel = 3;

struct AdaptiveIndirection {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  std::array<int, 3> cells{1, 1, 1};
  int maxLevel = 0;
  std::vector<uint8_t> level;   // per cell, i fastest, then j, then k
  std::vector<uint32_t> first;  // per cell: its block's first probe, counted from the set's first

  // (3^level + 1): probes per axis of a block.
  static int BlockSide(int level);
  // The cell holding p (clamped into the box) and p's coordinates in that cell's block lattice.
  size_t Locate(const Vec3& p, double t[3]) const;
};

class ProbeFile;
struct ProbeSetInfo;

// The raw coefficients at p of adaptive set `set` of `file` by the rule above.
ShCoeffs SampleAdaptiveSet(const ProbeFile& file, const ProbeSetInfo& set, const Vec3& p);

}  // namespace probebake::runtime
