#pragma once
// The exact mean of a lat-long map, each texel constant over its own solid angle, over every texel
// of a lat-long map of another size: the conservative remap (conservative_remap.h) of a lat-long
// resize, without cutting any texel. Both grids are bounded by meridians and parallels, so the
// overlap of two texels is a product, Ω(T ∩ T') = |Δφ ∩ Δφ'| · |Δcos θ ∩ Δcos θ'|, and the mean is
// separable: each input row is first averaged over the output's columns (interval overlaps in φ),
// then the rows over the output's rows (overlaps in cos θ). A same-size map returns its texels; a
// halving is the solid-angle weighted 2×2 mean; energy is conserved to rounding.
//
// Deterministic: each output row is computed on its own, in parallel.
#include "probebake/sphere/env_map.h"

namespace probebake {

// Writes the exact mean of `in` over every texel of `out` (R, G, B; alpha 1); both lat-long.
void LatLongOverLatLong(const EnvMap& in, EnvMap& out);

}  // namespace probebake
