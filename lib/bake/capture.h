#pragma once
// A reflection probe: the radiance arriving at a point, rendered into a cube with the probe
// integrator (integrator.h). Each texel averages `samples` rays on a stratified grid over its
// footprint, each with its own random stream (bit-identical for any thread count). Punctual
// lights are invisible to rays, as they are to engines' reflection probes: they show only in what
// they light.
#include "bake/integrator.h"
#include "sphere/env_map.h"

namespace probebake {

EnvMap CaptureCube(const BakeWorld& world, const Vec3& at, int size, int samples, uint64_t seed);

}  // namespace probebake
