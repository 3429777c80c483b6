#pragma once
// Conservative remapping (as climate models regrid fluxes): each input texel is constant over its
// own solid angle, and its integral L·Ω_in is shared among the output texels in proportion to the
// exact solid angle of their overlap with it. Summed per output texel and divided by the output
// texel's exact solid angle, this is the exact mean of the input over the output texel's footprint,
// and the energy ∫ L dω of every channel is conserved by construction.
//
// How the overlaps are found: each input texel's outline is mapped onto the sphere and then into
// a chart of the output layout in which the output texels' edges are straight lines, where it is
// clipped against the output grid (Sutherland–Hodgman). The charts:
//   - cube: each face, gnomonic (great circles are straight lines): the outline is first clipped
//     to the face's pyramid of directions;
//   - octahedral: each of the 8 octants, whose central projection onto the octahedron is affine
//     in the map's coordinates;
//   - lat-long: the map's own (u, v), unwrapped across the seam, a pole inside the outline closed
//     along the pole row;
//   - mirror ball, angular: the map's own (a, b); −Z (the whole rim) as a vertex or inside the
//     outline is closed round the outside of the rim, where the disc's solid-angle form vanishes.
// A piece's solid angle is the integral of the chart's Jacobian over it, to second order from its
// area, centroid and second moments (exact for a quadratic Jacobian), and by the disc's exact
// contour integral near a disc's rim.
// An outline edge is exact where the input texel's edge is straight in the chart (cube and
// octahedral texels have great-circle edges, split at the octahedral folds; lat-long rows and
// columns are straight in a lat-long chart); elsewhere it is split into up to 128 chords, as many as
// keep the sliver between chord and edge below `edgeTolerance` × Ω_in (a lat-long row seen on a cube
// or octahedral map: chords moved off the row by their mean sag, so that their slivers cancel).
// Whatever the outline's own error, its pieces are rescaled to sum to the input texel's exact
// Ω_in, so no energy is lost.
// Where the geometry is degenerate (an outline with no vertex off a pole or the rim), the whole
// texel goes to the output texel at its centre: still conservative, only coarser there.
//
// Deterministic: input rows are cut into pieces in parallel, each row on its own, and the pieces are
// summed in input order.
#include <cstdint>
#include <vector>

#include "probebake/core/large_buffer.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

// Which output texels need their exact mean.
enum class OutputNeed : uint8_t {
  Exact,  // yes
  Near,   // no, but input texels centred here may still overlap texels that do
  Far,    // no, and neither do its neighbours: input texels centred here are skipped
};

struct RemapSums {
  using Buffer = std::vector<double, LargeBufferAllocator<double>>;  // image-sized: huge pages fault in faster
  Buffer sum;                                                        // Σ L·overlap, three per output texel (R, G, B)
  Buffer weight;                                                     // Σ overlap per output texel: its solid angle where fully covered
};

// Output texel index: (face · height + y) · width + x.
RemapSums ConservativeRemap(const EnvMap& source, Layout layout, int width, int height, const std::vector<OutputNeed>& need, double edgeTolerance);

}  // namespace probebake
