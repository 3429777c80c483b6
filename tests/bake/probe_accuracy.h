#pragma once
// What the probe-accuracy tests and tests/bench/probe_accuracy share: a scene and a sky made into
// a bake world, the error measure, and the plain estimator the new one is checked against.
#include <cmath>
#include <memory>

#include "probebake/transport/probe_bake.h"
#include "probebake/sh/projection.h"

namespace probebake::testing {

struct SkyWorld {
  Scene scene;
  RayTracer tracer;
  Environment sky;
  BakeWorld world;
  SkyWorld(Scene s, Environment e, int bounces = 2) : scene(std::move(s)), tracer(scene), sky(std::move(e)) {
    world.tracer = &tracer;
    world.environment = &sky;
    world.bounces = bounces;
    for (const Light& l : scene.lights) world.lights.push_back({l, {}, nullptr});
  }
  SkyWorld(const SkyWorld&) = delete;
};

// The probes of a point list at those points, baked as `probes` does.
inline std::vector<BakedProbe> BakePoints(const BakeWorld& world, const std::vector<Vec3>& points, const ProbeBakeSettings& settings) {
  return BakeProbes(world, {ProbeSet::Points(points)}, settings).sets[0];
}

inline double ShLuminance(const ShRgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// RMS over coefficients and channels of the difference, relative to |L_0|'s luminance of the
// reference: the README's measure.
inline double RelativeRmsError(const ShCoeffs& got, const ShCoeffs& reference) {
  double e2 = 0;
  for (int i = 0; i < got.count; ++i)
    for (int c = 0; c < 3; ++c) e2 += (got.c[i][c] - reference.c[i][c]) * (got.c[i][c] - reference.c[i][c]);
  return std::sqrt(e2 / (3.0 * got.count)) / std::abs(ShLuminance(reference.c[0]));
}

// The estimator before the sky's projection and peak draws: Σ L(d_k) Y(d_k) 4π/N over the probe's
// rays, the same rays and paths as BakeProbes casts (no punctual deltas: for worlds without lights).
inline ShCoeffs PlainProbeSum(const BakeWorld& world, const Vec3& at, int rays, uint64_t seed, uint64_t probeId) {
  Rng dirRng(StreamSeed(seed, probeId, 0x5eedull));
  const ProbeDirectionSet set = ProbeDirections(rays, dirRng);
  std::vector<Rng> rngs;
  rngs.reserve(rays);
  const StreamSeeds pathSeeds(seed, probeId);
  for (int k = 0; k < rays; ++k) rngs.emplace_back(pathSeeds(uint64_t(k) + 1));
  std::vector<ProbeRayResult> results(rays);
  TraceProbeRays(world, at, set.directions, rngs, results, FirstHitLattice(rays, seed, probeId));
  ShAccumulator acc(9);
  for (int k = 0; k < rays; ++k) acc.Add(set.directions[k], {results[k].radiance.x, results[k].radiance.y, results[k].radiance.z}, kFourPi / rays);
  return acc.Sum();
}

}  // namespace probebake::testing
