#include "bake/integrator.h"

#include <algorithm>

#include "core/error.h"

namespace probebake {
namespace {

struct SurfacePoint {
  Vec3 position, normal;  // the normal faces the incoming ray
  Vec3 albedo, emission;
  bool backFace;
  bool absorbs;  // a single-sided back face
};

SurfacePoint Shade(const RayTracer& tracer, const RayHit& hit, const Vec3& origin, const Vec3& dir) {
  const Scene& scene = tracer.GetScene();
  const Material& m = scene.materials[scene.triangleMaterial[hit.triangle]];
  SurfacePoint s;
  const Vec3 ng = tracer.GeometricNormal(hit);
  s.backFace = glm::dot(ng, dir) > 0.0;
  s.absorbs = s.backFace && !m.doubleSided;
  s.normal = s.backFace ? -ng : ng;
  s.position = origin + hit.t * dir;
  s.albedo = m.baseColor;
  s.emission = m.emissive;
  if (m.baseColorTexture >= 0 || m.emissiveTexture >= 0) {
    const Vec2 uv = tracer.HitUv(hit);
    float t[4];
    if (m.baseColorTexture >= 0) {
      scene.textures[m.baseColorTexture].Sample(uv, t);
      s.albedo *= Vec3(t[0], t[1], t[2]);
    }
    if (m.emissiveTexture >= 0) {
      scene.textures[m.emissiveTexture].Sample(uv, t);
      s.emission *= Vec3(t[0], t[1], t[2]);
    }
  }
  s.albedo = glm::clamp(s.albedo, 0.0, 1.0);
  return s;
}

double PowerHeuristic(double a, double b) { return a == 0.0 && b == 0.0 ? 1.0 : a * a / (a * a + b * b); }

}  // namespace

Vec3 CosineSampleHemisphere(const Vec3& n, Rng& rng) {
  // Malley's method: a point uniform in the unit disc (by rejection: no trigonometry, 4/π draws
  // on average) lifted onto the hemisphere has density cos θ / π.
  double x, y, r2;
  do {
    x = 2.0 * rng.Uniform() - 1.0;
    y = 2.0 * rng.Uniform() - 1.0;
    r2 = x * x + y * y;
  } while (r2 >= 1.0);
  const double z = std::sqrt(1.0 - r2);
  // Frisvad / Duff et al. 2017 orthonormal basis about n.
  const double sign = std::copysign(1.0, n.z), a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const Vec3 t{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Vec3 bt{b, sign + n.y * n.y * a, -n.y};
  return x * t + y * bt + z * n;  // unit already: an orthonormal basis and x² + y² + z² = 1
}

namespace {

// A path's state between the stages of a wave.
struct Path {
  Vec3 origin, direction;
  Vec3 beta{1, 1, 1};
  double bsdfPdf = 0.0;  // of the ray just cast; 0 for the probe's own ray (no MIS)
};

// A light sample's contribution to a path, throughput × arrival × scale, added if its shadow ray
// is clear. The sky's arrival is its radiance, read only then: most sky samples in a room are
// blocked, and the map's texels miss cache. `kind` groups the shadow rays that head alike (one
// punctual light each, then the emitters, then the sky), so that each packet's rays share their
// traversal.
struct PendingLight {
  uint32_t path;
  uint32_t kind;
  Vec3 throughput, arrival;
  double scale;
};

// The buffers of a wave, kept per thread so that a probe (or a capture's single path) does not
// allocate. Safe: a wave calls nothing that could run another wave on the same thread.
struct WaveScratch {
  std::vector<Path> paths;
  std::vector<uint32_t> active, next;
  std::vector<RayQuery> rays, shadowRays;
  std::vector<RayHit> hits;
  std::vector<PendingLight> pending;
  std::vector<uint32_t> kindStart, shadowOrder;
  std::vector<uint8_t> blocked;
};

// Paths [0, n) of TraceProbeRays, stage by stage: all live paths' rays to Embree at once, then
// each path's hit shaded in turn (queueing its light samples), then all the shadow rays at once.
// Each path draws its random numbers and adds its terms in the order a path traced alone would.
void TraceWave(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs,
               std::span<ProbeRayResult> results, WaveScratch& w) {
  const RayTracer& tracer = *world.tracer;
  const Environment& env = *world.environment;
  const uint32_t n = uint32_t(directions.size());
  const uint32_t lightKinds = uint32_t(world.lights.size()), emitterKind = lightKinds, skyKind = lightKinds + 1;
  w.paths.assign(n, Path{});
  w.active.resize(n);
  for (uint32_t k = 0; k < n; ++k) {
    w.paths[k].origin = origin;
    w.paths[k].direction = directions[k];
    w.active[k] = k;
    results[k] = ProbeRayResult{};
  }
  for (int depth = 0; !w.active.empty(); ++depth) {
    w.rays.resize(w.active.size());
    for (size_t a = 0; a < w.active.size(); ++a) w.rays[a] = {w.paths[w.active[a]].origin, w.paths[w.active[a]].direction, INFINITY};
    w.hits.resize(w.rays.size());
    tracer.Intersect(w.rays, w.hits);
    w.next.clear();
    w.pending.clear();
    w.shadowRays.clear();
    for (size_t a = 0; a < w.active.size(); ++a) {
      const uint32_t k = w.active[a];
      if (a + 1 < w.active.size() && w.hits[a + 1].hit) {
        // The sky's table entry the next path will draw first (a copy of its stream gives the
        // same number), fetched while this path is shaded: the table misses cache.
        Rng next = rngs[w.active[a + 1]];
        env.Prefetch(next.Uniform());
      }
      Path& path = w.paths[k];
      ProbeRayResult& r = results[k];
      Rng& rng = rngs[k];
      const RayHit& hit = w.hits[a];
      const Vec3& d = path.direction;
      const Vec3& beta = path.beta;
      ++r.rays;
      if (!hit.hit) {
        if (depth == 0) r.escaped = true;
        const double weight = depth == 0 ? 1.0 : PowerHeuristic(path.bsdfPdf, env.Pdf(d));
        r.radiance += beta * env.Radiance(d) * weight;
        continue;
      }
      const SurfacePoint s = Shade(tracer, hit, path.origin, d);
      if (depth == 0) r.backFace = s.backFace;
      if (s.absorbs) continue;
      if (s.emission.x > 0 || s.emission.y > 0 || s.emission.z > 0) {
        double weight = 1.0;
        if (depth > 0 && world.emitters) {  // this emitter could also have been drawn at the last vertex
          // The power heuristic of the bounce's pdf b against the light's a·t²/cos, scaled by cos
          // to need one division: (b cos)² / ((b cos)² + (a t²)²).
          const double cosLight = std::abs(glm::dot(tracer.GeometricNormal(hit), d));
          const double bsdf = path.bsdfPdf * cosLight, light = world.emitters->PdfArea(hit.instance, hit.triangle) * hit.t * hit.t;
          if (cosLight > 0 && light > 0) weight = bsdf * bsdf / (bsdf * bsdf + light * light);
        }
        r.radiance += beta * s.emission * weight;
      }
      if (depth >= world.bounces) continue;
      const Vec3 p = s.position + world.epsilon * s.normal;
      const Vec3 f = s.albedo * kInvPi;  // Lambertian BRDF
      const double skyU = rng.Uniform();
      const Vec3 throughput = beta * f;
      auto queue = [&](uint32_t kind, const Vec3& toward, double tfar, const Vec3& arrival, double scale) {
        ++r.rays;
        w.pending.push_back({k, kind, throughput, arrival, scale});
        w.shadowRays.push_back({p, toward, tfar});
      };
      for (uint32_t l = 0; l < lightKinds; ++l) {
        const LightArrival arrival = ArriveFrom(world.lights[l], s.position);
        const double c = glm::dot(s.normal, arrival.towardLight);
        if (c <= 0.0 || (arrival.illuminance.x <= 0 && arrival.illuminance.y <= 0 && arrival.illuminance.z <= 0)) continue;
        queue(l, arrival.towardLight, std::isinf(arrival.distance) ? INFINITY : arrival.distance * (1.0 - 1e-6), arrival.illuminance, c);
      }
      if (world.emitters && !world.emitters->Empty()) {
        const EmitterSampler::Sample e = world.emitters->Draw(rng);
        Vec3 toLight = e.position - s.position;
        const double dist2 = glm::dot(toLight, toLight), dist = std::sqrt(dist2);
        toLight *= 1.0 / dist;
        const double c = glm::dot(s.normal, toLight);
        const Material& lm = tracer.GetScene().materials[tracer.GetScene().triangleMaterial[e.triangle]];
        const double cosLightSigned = -glm::dot(tracer.GeometricNormal(e.instance, e.triangle), toLight);
        const double cosLight = lm.doubleSided ? std::abs(cosLightSigned) : cosLightSigned;
        if (c > 0.0 && cosLight > 0.0 && dist > world.epsilon) {
          RayHit at;
          at.instance = e.instance;
          at.triangle = e.triangle;
          at.u = e.u;
          at.v = e.v;
          Vec3 emission = lm.emissive;
          if (lm.emissiveTexture >= 0) {
            float t[4];
            tracer.GetScene().textures[lm.emissiveTexture].Sample(tracer.HitUv(at), t);
            emission *= Vec3(t[0], t[1], t[2]);
          }
          // c / pdf × the power heuristic, pdf = a·d²/cos against the bounce's c/π, as
          // c·a·d²·cos / ((a·d²)² + (cos·c/π)²): one division.
          const double light = e.pdfArea * dist2, bsdf = cosLight * c * kInvPi;
          queue(emitterKind, toLight, dist * (1.0 - 1e-4), emission, c * light * cosLight / (light * light + bsdf * bsdf));
        }
      }
      if (!env.IsBlack()) {
        if (const auto sample = env.Draw(skyU, rng)) {
          const double c = glm::dot(s.normal, sample->direction);
          if (c > 0.0) {  // c / pdf × the power heuristic against c/π = c·pdf / (pdf² + (c/π)²)
            const double bsdf = c * kInvPi;
            queue(skyKind, sample->direction, INFINITY, {}, c * sample->pdf / (sample->pdf * sample->pdf + bsdf * bsdf));
          }
        }
      }
      path.direction = CosineSampleHemisphere(s.normal, rng);
      path.bsdfPdf = glm::dot(s.normal, path.direction) * kInvPi;
      path.beta *= s.albedo;  // f cos / pdf
      path.origin = p;
      if (depth >= 1) {
        const double q = std::min(0.95, std::max({path.beta.x, path.beta.y, path.beta.z}));
        if (q <= 0.0 || rng.Uniform() >= q) continue;
        path.beta *= 1.0 / q;
      }
      w.next.push_back(k);
    }
    // The shadow rays grouped by kind (a counting sort, stable), traced, and each clear one's
    // contribution added in the order it was queued.
    w.kindStart.assign(skyKind + 2, 0);
    for (const PendingLight& q : w.pending) ++w.kindStart[q.kind + 1];
    for (uint32_t kind = 0; kind <= skyKind; ++kind) w.kindStart[kind + 1] += w.kindStart[kind];
    w.shadowOrder.resize(w.pending.size());
    w.rays.resize(w.pending.size());
    for (uint32_t q = 0; q < w.pending.size(); ++q) {
      const uint32_t slot = w.kindStart[w.pending[q].kind]++;
      w.shadowOrder[q] = slot;
      w.rays[slot] = w.shadowRays[q];
    }
    w.blocked.resize(w.rays.size());
    tracer.Occluded(w.rays, w.blocked);
    for (uint32_t q = 0; q < w.pending.size(); ++q) {
      if (w.blocked[w.shadowOrder[q]]) continue;
      const PendingLight& light = w.pending[q];
      const Vec3 arrival = light.kind == skyKind ? env.Radiance(w.shadowRays[q].direction) : light.arrival;
      results[light.path].radiance += light.throughput * arrival * light.scale;
    }
    w.active.swap(w.next);
  }
}

}  // namespace

void TraceProbeRays(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs,
                    std::span<ProbeRayResult> results) {
  PROBEBAKE_CHECK(rngs.size() == directions.size() && results.size() == directions.size(), "one random stream and result per path");
  thread_local WaveScratch scratch;
  const size_t wave = std::max<size_t>(1, world.wavePaths);
  for (size_t first = 0; first < directions.size(); first += wave) {
    const size_t n = std::min(wave, directions.size() - first);
    TraceWave(world, origin, directions.subspan(first, n), rngs.subspan(first, n), results.subspan(first, n), scratch);
  }
}

ProbeRayResult TraceProbeRay(const BakeWorld& world, const Vec3& origin, const Vec3& direction, Rng& rng) {
  ProbeRayResult result;
  TraceProbeRays(world, origin, {&direction, 1}, {&rng, 1}, {&result, 1});
  return result;
}

}  // namespace probebake
