#pragma once
// An adaptive probe set (`probes --adaptive`, probebake-probes(5) "Adaptive sets"): a sparse tree
// of bricks over the coarse cells of the box [min, max]. A brick at level 0 is a coarse cell's
// 2 × 2 × 2 corners; at level L ≥ 1 it is 4 × 4 × 4 probes, spacing cell / 3^L, over a cube of
// edge cell / 3^(L−1) (i fastest, then j, then k). The indirection grid has `subdivision` cells per
// coarse cell along each axis; each names the finest brick over it (its level and first probe),
// and that brick's cube is the aligned cube of its level holding the cell. Sampling a point p: p
// is clamped into the box, its indirection cell read (the one indirection fetch), and the 8 brick
// probes around p blended trilinearly; invalid probes get weight 0 and the valid ones are
// renormalised, unless all 8 are invalid (then their filled coefficients with the plain weights)
// — the grid rule of probe_file.h, inside the brick.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "probebake/runtime/sh.h"

namespace probebake::runtime {

inline constexpr int kMaxAdaptiveLevel = 3;

struct AdaptiveIndirection {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  std::array<int, 3> cells{1, 1, 1};  // coarse cells per axis
  int subdivision = 1;                // indirection cells per coarse cell along each axis
  int maxLevel = 0;
  std::vector<uint8_t> level;   // per indirection cell, i fastest, then j, then k
  std::vector<uint32_t> first;  // per indirection cell: its brick's first probe, counted from the set's first

  // Probes per axis of a brick: 2 at level 0, 4 above.
  static int BrickSide(int level);
  // Indirection cells per axis a brick at `level` covers.
  int BrickSpan(int level) const;
  std::array<int, 3> Cells() const { return {cells[0] * subdivision, cells[1] * subdivision, cells[2] * subdivision}; }
  // The indirection cell holding p (clamped into the box) and p's coordinates in its brick's lattice.
  size_t Locate(const Vec3& p, double t[3]) const;
};

class ProbeFile;
struct ProbeSetInfo;

// The raw coefficients at p of adaptive set `set` of `file` by the rule above.
ShCoeffs SampleAdaptiveSet(const ProbeFile& file, const ProbeSetInfo& set, const Vec3& p);

}  // namespace probebake::runtime
