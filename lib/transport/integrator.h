#pragma once
// The radiance arriving at a probe along one ray: a path tracer over Lambertian surfaces.
//   - emission at the probe ray's own hit;
//   - at each hit that may still reflect, the direct light of every light source (light_set.h: a
//     shadow ray each; the punctual lights with their falloffs, the emissive surfaces a point
//     drawn by emitted power) and of the environment (an importance-sampled shadow ray); the
//     emitters and the sky are combined with the bounce ray's hits of them by the power heuristic;
//   - a cosine-weighted diffuse bounce with the base colour, Russian roulette from the second.
// `bounces` counts diffuse reflections between emitter and probe: 0 gives what the probe sees
// directly, and a closed furnace of emission Le and albedo ρ gives Le(1 − ρ^(B+1)) / (1 − ρ).
// A first hit on a back face (the geometric normal facing away, whatever doubleSided says) is
// reported for the probe's validity; single-sided back faces absorb.
#include <span>
#include <vector>

#include "probebake/transport/emitters.h"
#include "probebake/transport/environment.h"
#include "probebake/transport/light_set.h"
#include "probebake/core/random.h"
#include "probebake/trace/ray_tracer.h"

namespace probebake {

struct BakeWorld {
  const RayTracer* tracer = nullptr;
  std::vector<BakeLight> lights;
  const Environment* environment = nullptr;
  const EmitterSampler* emitters = nullptr;  // none: emitters are found by bounce rays only
  // The light sources the paths sample (light_set.h). None: BakeProbeShard and CaptureMap make
  // them from `lights` and `emitters` (WorldLights); a caller of TraceProbeRays with lights or
  // emitters must give them.
  const LightSet* lightSet = nullptr;
  int bounces = 2;
  double epsilon = 1e-4;  // ray offset, scaled to the scene's size
  // Paths traced together (TraceProbeRays): their state stays in cache between the stages. Any
  // value gives the same results; 1 casts the same rays path by path (the benchmark's baseline).
  size_t wavePaths = 256;
  // The paths start on a surface of this normal, for the surface cache (surface_cache.h), their
  // first rays cosine-distributed: where the first ray escapes, the sky's peaks are left out
  // (the probe's rays add them at the surface by next-event estimation), and an emitter it hits
  // is weighed by the power heuristic against the cache's own emitter draws at the surface.
  bool fromSurfaceCache = false;
  Vec3 surfaceNormal{0, 0, 0};
};

// What a ray's hit looks like to the integrator: the normal facing the incoming ray, the clamped
// base colour, the emission.
struct SurfacePoint {
  Vec3 position, normal;
  Vec3 albedo, emission;
  bool backFace;
  bool absorbs;  // a single-sided back face
};
SurfacePoint Shade(const RayTracer& tracer, const RayHit& hit, const Vec3& origin, const Vec3& dir);

struct ProbeRayResult {
  Vec3 radiance{0, 0, 0};
  Vec3 firstEmission{0, 0, 0};  // the part of `radiance` emitted by the first hit (a function of the direction alone)
  bool backFace = false;
  int32_t backFaceSource = -1;  // that back face's Scene::SourceOf (−1: none, or not known)
  bool escaped = false;         // the first ray left the scene
  uint32_t rays = 0;            // rays cast (intersections and shadow rays), for the rays/s figures
};

// The random numbers of a path's first hit that a caller may choose instead of the path's stream:
// the table entry of its sky sample and the point of the unit square its bounce is made from
// (CosineHemisphereFromSquare). Each must be uniform on [0, 1) for the path alone; spread over many
// paths (the probe bake lays them on a lattice along its directions' curve, probe_bake.cpp) they
// stratify the first hits' light across the paths instead of leaving each to chance.
struct FirstHitUniforms {
  double sky = 0.0;
  double bounce[2] = {0.0, 0.0};
};

ProbeRayResult TraceProbeRay(const BakeWorld& world, const Vec3& origin, const Vec3& direction, Rng& rng);
// Many paths from one point, each with its own stream: results[k] is what TraceProbeRay gives for
// directions[k] and rngs[k], bit for bit, but the paths advance together, stage by stage, so that
// Embree gets their rays in packets (RayTracer's batch calls) and each stage's code stays in cache.
// With `firstHit` (one per path), path k's first hit takes firstHit[k] instead of drawing those
// numbers from rngs[k].
void TraceProbeRays(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs,
                    std::span<ProbeRayResult> results, std::span<const FirstHitUniforms> firstHit = {});

// The backFaceSource of more than half of the results that hit a back face, or −1 when none
// has such a majority (or none hit one).
int32_t MajorityBackFaceSource(std::span<const ProbeRayResult> results);

// A direction on the hemisphere about n with density cos θ / π.
Vec3 CosineSampleHemisphere(const Vec3& n, Rng& rng);
// The same from a point of the unit square, uniform there (Shirley and Chiu's concentric map onto
// the disc, lifted): neighbouring points give neighbouring directions, so a stratified set of
// points gives a stratified set of directions.
Vec3 CosineHemisphereFromSquare(const Vec3& n, double u0, double u1);

}  // namespace probebake
