#pragma once
// Resampling an environment map into another layout or size.
//
// Where the output is coarser than the input, or up to 2× finer along each axis (its texel's solid
// angle at least `exactAbove` = 1/4 of the input texel's under its centre), each output texel is the
// exact mean of the input over its footprint, each input texel taken as constant over its own
// solid angle: out(T) = Σ_in L_in · Ω(T ∩ T_in) / Ω(T), by conservative remapping
// (resample/conservative_remap.h; from a lat-long to a cube or a lat-long in closed form instead:
// resample/latlong_over_cube.h, resample/latlong_over_latlong.h). The energy ∫ L dω of every channel is then conserved exactly (to
// float rounding), a same-size conversion in the same layout returns the input unchanged, and a
// one-texel sun stays where it was, with its energy.
// Where the output is finer still (magnification), a texel is the solid-angle-weighted mean of
// bilinear taps (sphere/sampler_detail.h, continuous across every seam): one at its centre, or 2×2 where
// it covers more than 0.16 of an input texel. That is smooth, but not energy exact: a magnified
// region's integral moves by the bilinear filter's error (see the README's "How it resamples").
// Disc-layout output texels outside the disc get alpha 0 and the colour of their own footprint's
// part inside the disc, or of the rim when they have none.
#include "probebake/sphere/env_map.h"

namespace probebake {

// Exact: as above. Fast: no exact footprints; each output texel is the solid-angle-weighted mean of
// k × k bilinear taps, k = round(√ρ) (at most 64) with ρ its size over that of the input texels under
// its centre (so taps are about one input texel apart, and a reduction still averages what it
// covers), one tap where the output is at most 2.25× as coarse as the input, or finer; within ~15°
// of a lat-long's poles (a 2:1 map) against copies of its rows averaged over 2^L columns. Not
// energy exact: for previews and build pipelines that trade accuracy for time (README "Speed
// against accuracy").
enum class ResampleQuality { Exact, Fast };

struct ResampleOptions {
  ResampleQuality quality = ResampleQuality::Exact;  // Fast ignores the two fields below
  // Output texels whose solid angle is at least this fraction of that of the input texel under
  // their centre get the exact footprint mean; finer ones are magnified bilinearly. 0 = exact
  // everywhere (blocky where magnified), infinity = bilinear everywhere.
  double exactAbove = 0.25;
  // Where an input texel's edge is curved in the output layout's chart, it is split into chords
  // until the sliver between edge and chords is below this fraction of the texel's solid angle
  // (resample/conservative_remap.h).
  double edgeTolerance = 3e-6;
};

EnvMap Resample(const EnvMap& source, Layout layout, int width, int height, const ResampleOptions& options = {});

// ∫ L dω over the sphere for each of R, G, B, in double, with exact texel solid angles.
struct ChannelIntegral {
  double rgb[3] = {0, 0, 0};
};
ChannelIntegral IntegrateSphere(const EnvMap& map);

}  // namespace probebake
