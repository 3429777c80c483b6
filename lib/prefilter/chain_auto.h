#pragma once
// `prefilter --size auto` and `--levels auto`: the chain's base size and level count from the
// map's content and an error target, in chain_error.h's measure (the solid-angle-weighted relative
// RMS difference).
//   Size: the smallest power-of-two face edge s (8 up to the map's own resolution R: a lat-long's
//   width / 4, a cube's face, any other layout's width / 2, rounded up to a power of two) whose
//   level 0, upsampled to R, differs from level 0 made at R by at most the target: finer faces
//   would add detail below the target.
//   Levels: the fewest levels n (2 up to DefaultLevelCount(size)) for which a runtime that blends
//   the two levels around a roughness linearly (lod = r (n − 1), as trilinear mip filtering does)
//   reproduces every level of the full chain, at that level's roughness and size, within the
//   target: more levels would change the result by less than it.
#include <vector>

#include "probebake/prefilter/prefilter.h"

namespace probebake {

struct ChainSizeChoice {
  int size = 0;
  double error = 0;         // the measure at the size chosen (0 when it is R)
  double coarserError = 0;  // at half the size chosen, above the target (0 when the size is 8)
  int resolution = 0;       // R, the map's own
};
ChainSizeChoice AutoChainSize(const EnvMap& source, double target);

struct ChainLevelsChoice {
  int levels = 0;
  double error = 0;       // the worst level's measure at the count chosen (0: the full chain)
  double fewerError = 0;  // with one level fewer, above the target (0 when the count is 2)
};
// `options` with its size set (its levels are ignored).
ChainLevelsChoice AutoChainLevels(const EnvMap& source, const PrefilterOptions& options, double target);

}  // namespace probebake
