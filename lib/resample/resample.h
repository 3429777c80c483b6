#pragma once
// Resampling an environment map into another layout or size.
//
// Each output texel is the solid-angle-weighted mean of the input over the texel's footprint:
//   out(T) = ∫_T L dω / ∫_T dω.
// With ρ = Ω_out / Ω_in the ratio of the output texel's solid angle to the input texels' there,
// the integral is a k×k product rule over the texel in the output's own pixel coordinates, each
// node weighted by the output layout's Jacobian dω/dA and reading the input bilinearly, with
// k = max(3, ceil(2.5 · sqrt(ρ))) for ρ > 1/4, so the nodes are at most 0.4 input texels apart.
// Where the output is more than 4× finer (ρ ≤ 1/4), one bilinear tap at the texel centre is the
// footprint mean to first order. A reduction by more than 64× in texel count first halves the
// source in its own layout, step by step. The bilinear lookups are continuous across every seam (sphere/sampler.h).
// Disc-layout output texels outside the disc get alpha 0 and the rim's colour.
#include "sphere/env_map.h"

namespace probebake {

struct ResampleOptions {
  // Nodes per input texel along each axis of the footprint, and at least minNodes per axis once
  // the output texel covers more than minNodesAbove of an input texel: two nodes cannot
  // integrate the kink of a bilinear tent, and a one-texel 6500-nit sun (sunset.exr) then drifts
  // the energy of an angular map by 9.5e-4; three keep it at 1.4e-4. Measured against the same
  // filter at 8 nodes per texel (tests/resample/resample_test.cpp), 2.5 / 3 is as accurate as
  // 3 / 1 and 30% faster on lat-long → cube. (Refining only high-contrast footprints was tried
  // and rejected: refining some texels and not others biased studio.exr's integral by 1e-3.)
  double nodesPerInputTexel = 2.5;
  int minNodes = 3;
  double minNodesAbove = 0.25;
  int maxNodesPerAxis = 32;
  // Halve the source first when the output has under 1/64 of its texels (see Resample).
  bool prereduce = true;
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
