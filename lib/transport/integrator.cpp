#include "probebake/transport/integrator.h"

#include <algorithm>

#include "probebake/core/error.h"
#include "probebake/trace/ray_tracer_detail.h"
#include "probebake/transport/environment_detail.h"

namespace probebake {

SurfacePoint Shade(const RayTracer& tracer, const RayHit& hit, const Vec3& origin, const Vec3& dir) {
  const Scene& scene = tracer.GetScene();
  const Material& m = scene.materials[scene.triangleMaterial[hit.triangle]];
  SurfacePoint s;
  const Vec3 ng = tracer.GeometricNormal(hit);
  s.backFace = glm::dot(ng, dir) > 0.0;
  s.absorbs = s.backFace && !m.doubleSided;
  s.normal = s.backFace ? -ng : ng;
  s.position = origin + hit.t * dir;
  s.albedo = Vec3(scene.BaseColor(hit.triangle, hit.u, hit.v));
  s.emission = scene.Emission(hit.triangle, hit.u, hit.v);
  s.albedo = glm::clamp(s.albedo, 0.0, 1.0);
  return s;
}

namespace {

double PowerHeuristic(double a, double b) { return a == 0.0 && b == 0.0 ? 1.0 : a * a / (a * a + b * b); }

// Malley's method: a point (x, y) uniform in the unit disc (r2 = x² + y²) lifted onto the
// hemisphere about n has density cos θ / π.
Vec3 LiftFromDisc(const Vec3& n, double x, double y, double r2) {
  const double z = std::sqrt(std::max(0.0, 1.0 - r2));
  // Frisvad / Duff et al. 2017 orthonormal basis about n.
  const double sign = std::copysign(1.0, n.z), a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const Vec3 t{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Vec3 bt{b, sign + n.y * n.y * a, -n.y};
  return x * t + y * bt + z * n;  // unit already: an orthonormal basis and x² + y² + z² = 1
}

}  // namespace

Vec3 CosineSampleHemisphere(const Vec3& n, Rng& rng) {
  // The point in the disc by rejection: no trigonometry, 4/π draws on average.
  double x, y, r2;
  do {
    x = 2.0 * rng.Uniform() - 1.0;
    y = 2.0 * rng.Uniform() - 1.0;
    r2 = x * x + y * y;
  } while (r2 >= 1.0);
  return LiftFromDisc(n, x, y, r2);
}

Vec3 CosineHemisphereFromSquare(const Vec3& n, double u0, double u1) {
  // Shirley and Chiu 1997: the square's concentric squares onto the disc's concentric circles,
  // area-preserving and continuous, so strata of the square stay compact in the disc.
  const double a = 2.0 * u0 - 1.0, b = 2.0 * u1 - 1.0;
  if (a == 0.0 && b == 0.0) return n;
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = 0.25 * kPi * (b / a);
  } else {
    r = b;
    phi = 0.5 * kPi - 0.25 * kPi * (a / b);
  }
  return LiftFromDisc(n, r * std::cos(phi), r * std::sin(phi), r * r);
}

namespace {

// A path's state between the stages of a wave.
struct Path {
  Vec3 origin, direction;
  Vec3 beta{1, 1, 1};
  double bsdfPdf = 0.0;  // of the ray just cast; 0 for the probe's own ray (no MIS)
};

// A hit that gathers light and bounces: what the stages after shading need of it.
struct Vertex {
  uint32_t path;
  Vec3 position, normal, albedo;
  Vec3 offset;      // the position lifted off the surface, where its rays start
  Vec3 throughput;  // of the path so far times the BRDF, for its light samples
  double skyU;      // its first random number: the sky sample's table entry
};

// A light sample's contribution to a path, throughput × arrival × scale, added if its shadow ray
// (the same index in WaveScratch::shadowRays) is clear. For the sky, `arrival` holds the sample's
// direction: its radiance is read only then (most sky samples in a room are blocked, and the
// map's texels miss cache).
struct PendingLight {
  uint32_t path;
  bool sky;
  Vec3 throughput, arrival;
  double scale;
};

// The buffers of a wave, kept per thread so that a probe (or a capture's single path) does not
// allocate. Safe: a wave calls nothing that could run another wave on the same thread.
struct WaveScratch {
  std::vector<Path> paths;
  std::vector<uint32_t> active, next;
  RayBatch rays, shadowRays;
  std::vector<Vertex> vertices;
  std::vector<PendingLight> pending;  // the first pendingCount are queued
  size_t pendingCount = 0;

  // Queues a light sample if `accept`, without branching on it: whether a sample faces its
  // surface goes either way at random, and the mispredicted branches cost more than the work.
  void Queue(bool accept, const Vertex& v, bool sky, const Vec3& toward, double tfar, const Vec3& arrival, double scale) {
    pending[pendingCount] = {v.path, sky, v.throughput, sky ? toward : arrival, scale};
    pendingCount += accept;
    shadowRays.AddIf(accept, v.offset, toward, tfar);
  }
};

// The wave's paths, one per direction, start at the probe (or at a surface point of the cache,
// whose cosine-weighted rays carry their pdf for MIS).
void StartPaths(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<ProbeRayResult> results, WaveScratch& w) {
  const uint32_t n = uint32_t(directions.size());
  w.paths.assign(n, Path{});
  w.active.resize(n);
  for (uint32_t k = 0; k < n; ++k) {
    w.paths[k].origin = origin;
    w.paths[k].direction = directions[k];
    if (world.fromSurfaceCache) w.paths[k].bsdfPdf = std::max(0.0, glm::dot(world.surfaceNormal, directions[k])) * kInvPi;
    w.active[k] = k;
    results[k] = ProbeRayResult{};
  }
}

// The hits of the rays just traced: the sky where a ray left, emission where it landed, and the
// vertices that go on to gather light and bounce.
void ShadeHits(const BakeWorld& world, int depth, std::span<ProbeRayResult> results, WaveScratch& w) {
  const RayTracer& tracer = *world.tracer;
  const Scene& scene = tracer.GetScene();
  const Environment& env = *world.environment;
  w.vertices.clear();
  for (size_t a = 0; a < w.active.size(); ++a) {
    const uint32_t k = w.active[a];
    const Path& path = w.paths[k];
    ProbeRayResult& r = results[k];
    const RayHit hit = tracer.Hit(w.rays, a);
    const Vec3& d = path.direction;
    ++r.rays;
    if (!hit.hit) {
      if (depth == 0) r.escaped = true;
      if (depth == 0 && world.fromSurfaceCache) {
        r.radiance += path.beta * env.RadianceOutsidePeaks(d);
        continue;
      }
      const double weight = depth == 0 ? 1.0 : PowerHeuristic(path.bsdfPdf, env.Pdf(d));
      r.radiance += path.beta * env.Radiance(d) * weight;
      continue;
    }
    const SurfacePoint s = Shade(tracer, hit, path.origin, d);
    if (depth == 0) r.backFace = s.backFace;
    if (depth == 0 && s.backFace) r.backFaceSource = scene.SourceOf(hit.instance, hit.triangle);
    if (s.absorbs) continue;
    if (s.emission.x > 0 || s.emission.y > 0 || s.emission.z > 0) {
      double weight = 1.0;
      if ((depth > 0 || world.fromSurfaceCache) && world.emitters) {  // this emitter could also have been drawn at the last vertex
        // The power heuristic of the bounce's pdf b against the light's a·t²/cos, scaled by cos
        // to need one division: (b cos)² / ((b cos)² + (a t²)²).
        const double cosLight = std::abs(glm::dot(tracer.GeometricNormal(hit), d));
        const double bsdf = path.bsdfPdf * cosLight, light = world.emitters->PdfArea(hit.instance, hit.triangle) * hit.t * hit.t;
        if (cosLight > 0 && light > 0) weight = bsdf * bsdf / (bsdf * bsdf + light * light);
      }
      r.radiance += path.beta * s.emission * weight;
      if (depth == 0) r.firstEmission = path.beta * s.emission * weight;
    }
    if (depth >= world.bounces) continue;
    w.vertices.push_back({k, s.position, s.normal, s.albedo, s.position + world.epsilon * s.normal, path.beta * (s.albedo * kInvPi), 0.0});
  }
}

// Each vertex's light samples, grouped by light (the light set's, then the sky),
// queued with their shadow rays. Each vertex's first random number picks its sky sample's table
// entry: fetched first, read after the lights and emitters (the table misses cache).
void QueueLightSamples(const BakeWorld& world, int depth, std::span<Rng> rngs, std::span<const FirstHitUniforms> firstHit, WaveScratch& w) {
  const Environment& env = *world.environment;
  const bool given = depth == 0 && !firstHit.empty();
  for (Vertex& v : w.vertices) {
    v.skyU = given ? firstHit[v.path].sky : rngs[v.path].Uniform();
    env.Prefetch(v.skyU);
  }
  static const LightSet kNoLights;  // a world without lights or emitters may come without a set
  const std::vector<const LightSource*>& lights = (world.lightSet ? *world.lightSet : kNoLights).All();
  w.pending.resize(w.vertices.size() * (lights.size() + 1) + 1);  // room for every sample, and one written past
  w.pendingCount = 0;
  w.shadowRays.Clear();
  for (const LightSource* light : lights) {
    const LightKind kind = light->Kind();
    for (const Vertex& v : w.vertices) {
      const LightSample s = light->Sample({v.position, v.normal, world.epsilon}, rngs[v.path]);
      const double c = glm::dot(v.normal, s.towardLight);
      w.Queue(c > 0.0 && s.lit, v, false, s.towardLight, s.shadowDistance, s.arrival, NextEventScale(kind, c, s));
    }
  }
  if (!env.IsBlack())
    for (const Vertex& v : w.vertices) {
      const auto sample = env.Draw(v.skyU, rngs[v.path]);
      if (!sample) continue;
      const double c = glm::dot(v.normal, sample->direction);
      // c / pdf × the power heuristic against c/π = c·pdf / (pdf² + (c/π)²)
      const double bsdf = c * kInvPi;
      w.Queue(c > 0.0, v, true, sample->direction, INFINITY, {}, c * sample->pdf / (sample->pdf * sample->pdf + bsdf * bsdf));
    }
}

// The bounces, with Russian roulette from the second; the paths that go on become w.next.
void Bounce(int depth, std::span<Rng> rngs, std::span<const FirstHitUniforms> firstHit, WaveScratch& w) {
  w.next.clear();
  const bool given = depth == 0 && !firstHit.empty();
  for (const Vertex& v : w.vertices) {
    Path& path = w.paths[v.path];
    Rng& rng = rngs[v.path];
    path.direction =
        given ? CosineHemisphereFromSquare(v.normal, firstHit[v.path].bounce[0], firstHit[v.path].bounce[1]) : CosineSampleHemisphere(v.normal, rng);
    path.bsdfPdf = glm::dot(v.normal, path.direction) * kInvPi;
    path.beta *= v.albedo;  // f cos / pdf
    path.origin = v.offset;
    if (depth >= 1) {
      const double q = std::min(0.95, std::max({path.beta.x, path.beta.y, path.beta.z}));
      if (q <= 0.0 || rng.Uniform() >= q) continue;
      path.beta *= 1.0 / q;
    }
    w.next.push_back(v.path);
  }
}

// Each clear shadow ray's contribution, in the order it was queued.
void AddClearLightSamples(const Environment& env, std::span<ProbeRayResult> results, WaveScratch& w) {
  for (size_t q = 0; q < w.pendingCount; ++q) {
    const PendingLight& light = w.pending[q];
    ++results[light.path].rays;
    if (w.shadowRays.Blocked(q)) continue;
    const Vec3 arrival = light.sky ? env.Radiance(light.arrival) : light.arrival;
    results[light.path].radiance += light.throughput * arrival * light.scale;
  }
}

// Paths [0, n) of TraceProbeRays, stage by stage. Each stage is a short loop over the wave's
// paths, so the processor overlaps one path's square roots and divisions with the next path's;
// the light samples come out grouped by light, so each packet of shadow rays heads one way. Each
// path still draws its random numbers, and adds its terms, in the order it would traced alone.
void TraceWave(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs, std::span<ProbeRayResult> results,
               std::span<const FirstHitUniforms> firstHit, WaveScratch& w) {
  const RayTracer& tracer = *world.tracer;
  StartPaths(world, origin, directions, results, w);
  for (int depth = 0; !w.active.empty(); ++depth) {
    w.rays.Clear();
    for (uint32_t k : w.active) w.rays.Add(w.paths[k].origin, w.paths[k].direction, INFINITY);
    tracer.Intersect(w.rays);
    ShadeHits(world, depth, results, w);
    QueueLightSamples(world, depth, rngs, firstHit, w);
    Bounce(depth, rngs, firstHit, w);
    tracer.Occluded(w.shadowRays);
    AddClearLightSamples(*world.environment, results, w);
    w.active.swap(w.next);
  }
}

}  // namespace

void TraceProbeRays(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs,
                    std::span<ProbeRayResult> results, std::span<const FirstHitUniforms> firstHit) {
  PROBEBAKE_CHECK(rngs.size() == directions.size() && results.size() == directions.size(), "one random stream and result per path");
  PROBEBAKE_CHECK(firstHit.empty() || firstHit.size() == directions.size(), "first-hit numbers for every path or none");
  PROBEBAKE_CHECK(world.lightSet || (world.lights.empty() && !world.emitters), "a world with lights or emitters is traced with its light set");
  thread_local WaveScratch scratch;
  const size_t wave = std::max<size_t>(1, world.wavePaths);
  for (size_t first = 0; first < directions.size(); first += wave) {
    const size_t n = std::min(wave, directions.size() - first);
    TraceWave(world, origin, directions.subspan(first, n), rngs.subspan(first, n), results.subspan(first, n),
              firstHit.empty() ? firstHit : firstHit.subspan(first, n), scratch);
  }
}

ProbeRayResult TraceProbeRay(const BakeWorld& world, const Vec3& origin, const Vec3& direction, Rng& rng) {
  ProbeRayResult result;
  TraceProbeRays(world, origin, {&direction, 1}, {&rng, 1}, {&result, 1});
  return result;
}

int32_t MajorityBackFaceSource(std::span<const ProbeRayResult> results) {
  // Boyer and Moore's vote: the one candidate that can hold a majority, then its count.
  int32_t candidate = -1;
  size_t votes = 0, backFaces = 0, held = 0;
  for (const ProbeRayResult& r : results) {
    if (!r.backFace) continue;
    ++backFaces;
    if (votes == 0) candidate = r.backFaceSource;
    votes = r.backFaceSource == candidate ? votes + 1 : votes - 1;
  }
  for (const ProbeRayResult& r : results) held += r.backFace && r.backFaceSource == candidate;
  return 2 * held > backFaces ? candidate : -1;
}

}  // namespace probebake
