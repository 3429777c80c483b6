#pragma once
// A reflection probe: the radiance arriving at a point, rendered into a cube with the probe
// integrator (integrator.h). Each texel averages `samples` rays over its footprint, at points
// stratified on a grid of cells and in each texel axis alone (core/multi_jitter.h), each with its
// own random stream (bit-identical for any thread count); a row's rays are traced together, in
// waves. Punctual lights are invisible to rays, as they are to engines' reflection probes: they show only in what
// they light.
#include "probebake/transport/integrator.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

// In any layout (a cube or an octahedral map for probes that store one); disc texels outside
// the disc stay black.
EnvMap CaptureMap(const BakeWorld& world, const Vec3& at, Layout layout, int width, int height, int samples, uint64_t seed);
inline EnvMap CaptureCube(const BakeWorld& world, const Vec3& at, int size, int samples, uint64_t seed) {
  return CaptureMap(world, at, Layout::Cube, size, size, samples, seed);
}

}  // namespace probebake
