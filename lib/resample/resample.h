#pragma once
// Resampling an environment map into another layout or size.
//
// Each output texel is the solid-angle-weighted mean of the input over the texel's footprint:
//   out(T) = ∫_T L dω / ∫_T dω.
// Where the output texel is larger than the input texels it covers (ratio ρ = Ω_out / Ω_in > 1),
// the integral is a k×k product rule over the texel in the output's own pixel coordinates, each
// node weighted by the output layout's Jacobian dω/dA and reading the input bilinearly, with
// k = ceil(nodesPerInputTexel · sqrt(ρ)), so the nodes are at most a third of an input texel apart.
// Where the output is finer (ρ ≤ 1), one bilinear tap at the texel centre is the footprint mean
// to first order. The bilinear lookups are continuous across every seam (sphere/sampler.h).
// Disc-layout output texels outside the disc get alpha 0 and the rim's colour.
#include <functional>

#include "sphere/env_map.h"

namespace probebake {

struct ResampleOptions {
  // Nodes per input texel along each axis of the footprint. 3 keeps the solid-angle integral of
  // sunset.exr (a 6500-nit sun in one texel) within 4.1e-4 through every layout; 2 lets it drift
  // 9.5e-4, and costs only ~15% less, since most of the time is per texel, not per node.
  // (Adaptive refinement of high-contrast footprints was tried and rejected: refining only some
  // texels biases the integral, and studio.exr drifted 1e-3.)
  double nodesPerInputTexel = 3.0;
  int maxNodesPerAxis = 32;
  // Map every node exactly instead of interpolating from texel corners: the slow reference that
  // tests check the fast path against.
  bool exactNodes = false;
};

EnvMap Resample(const EnvMap& source, Layout layout, int width, int height, const ResampleOptions& options = {});

// ∫ L dω over the sphere for each of R, G, B, in double, with exact texel solid angles.
struct ChannelIntegral {
  double rgb[3] = {0, 0, 0};
};
ChannelIntegral IntegrateSphere(const EnvMap& map);

}  // namespace probebake
