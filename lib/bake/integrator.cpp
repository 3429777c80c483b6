#include "bake/integrator.h"

#include <algorithm>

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

ProbeRayResult TraceProbeRay(const BakeWorld& world, const Vec3& origin, const Vec3& direction, Rng& rng) {
  const RayTracer& tracer = *world.tracer;
  const Environment& env = *world.environment;
  ProbeRayResult r;
  Vec3 beta{1, 1, 1}, o = origin, d = direction;
  double bsdfPdf = 0.0;  // of the ray just cast; 0 for the probe's own ray (no MIS)
  for (int depth = 0;; ++depth) {
    const RayHit hit = tracer.Intersect(o, d, 0.0, INFINITY);
    ++r.rays;
    if (!hit.hit) {
      if (depth == 0) r.escaped = true;
      const double w = depth == 0 ? 1.0 : PowerHeuristic(bsdfPdf, env.Pdf(d));
      r.radiance += beta * env.Radiance(d) * w;
      break;
    }
    const SurfacePoint s = Shade(tracer, hit, o, d);
    if (depth == 0) r.backFace = s.backFace;
    if (s.absorbs) break;
    if (s.emission.x > 0 || s.emission.y > 0 || s.emission.z > 0) {
      double w = 1.0;
      if (depth > 0 && world.emitters) {  // this emitter could also have been drawn at the last vertex
        const double cosLight = std::abs(glm::dot(tracer.GeometricNormal(hit), d));
        const double lightPdf = cosLight > 0 ? world.emitters->PdfArea(hit.instance, hit.triangle) * hit.t * hit.t / cosLight : 0.0;
        w = PowerHeuristic(bsdfPdf, lightPdf);
      }
      r.radiance += beta * s.emission * w;
    }
    if (depth >= world.bounces) break;
    const Vec3 p = s.position + world.epsilon * s.normal;
    const Vec3 f = s.albedo * kInvPi;  // Lambertian BRDF
    const double skyU = rng.Uniform();
    env.Prefetch(skyU);  // read while the lights and emitters are sampled
    for (const BakeLight& light : world.lights) {
      const LightArrival a = ArriveFrom(light, s.position);
      const double c = glm::dot(s.normal, a.towardLight);
      if (c <= 0.0 || (a.illuminance.x <= 0 && a.illuminance.y <= 0 && a.illuminance.z <= 0)) continue;
      ++r.rays;
      if (!tracer.Occluded(p, a.towardLight, 0.0, std::isinf(a.distance) ? INFINITY : a.distance * (1.0 - 1e-6)))
        r.radiance += beta * f * a.illuminance * c;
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
        ++r.rays;
        if (!tracer.Occluded(p, toLight, 0.0, dist * (1.0 - 1e-4))) {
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
          const double lightPdf = e.pdfArea * dist2 / cosLight;
          const double w = PowerHeuristic(lightPdf, c * kInvPi);
          r.radiance += beta * f * emission * (c / lightPdf * w);
        }
      }
    }
    if (!env.IsBlack()) {
      if (const auto sample = env.Draw(skyU, rng)) {
        const double c = glm::dot(s.normal, sample->direction);
        if (c > 0.0) {
          ++r.rays;
          if (!tracer.Occluded(p, sample->direction, 0.0, INFINITY)) {
            const double w = PowerHeuristic(sample->pdf, c * kInvPi);
            r.radiance += beta * f * env.Radiance(sample->direction) * (c / sample->pdf * w);
          }
        }
      }
    }
    d = CosineSampleHemisphere(s.normal, rng);
    bsdfPdf = glm::dot(s.normal, d) * kInvPi;
    beta *= s.albedo;  // f cos / pdf
    o = p;
    if (depth >= 1) {
      const double q = std::min(0.95, std::max({beta.x, beta.y, beta.z}));
      if (q <= 0.0 || rng.Uniform() >= q) break;
      beta *= 1.0 / q;
    }
  }
  return r;
}

}  // namespace probebake
