#include "probebake/transport/emitters.h"

#include <algorithm>

namespace probebake {

EmitterSampler::EmitterSampler(const Scene& scene) : LightSource(LightKind::Surface, true), scene_(scene) {
  size_t slots = scene.TriangleCount();
  for (const MeshInstance& m : scene.instances) {
    instanceSlot_.push_back(slots);
    slots += m.triangleCount;
  }
  pdfArea_.assign(slots, 0.0);
  std::vector<double> power, area;
  auto consider = [&](int32_t instance, uint32_t t, const Mat4* toWorld) {
    const Material& m = scene.materials[scene.triangleMaterial[t]];
    const double y = 0.2126 * m.emissive.x + 0.7152 * m.emissive.y + 0.0722 * m.emissive.z;
    if (!(y > 0.0)) return;
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = scene.positions[scene.indices[3 * size_t(t) + k]];
      if (toWorld) p[k] = Vec3(*toWorld * glm::dvec4(p[k], 1.0));
    }
    const double ar = 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    if (!(ar > 0.0)) return;
    const Vec3 normal = toWorld ? glm::normalize(scene.instances[size_t(instance)].NormalToWorld() * scene.FrontNormal(t)) : scene.FrontNormal(t);
    emitters_.push_back({instance, t, p[0], p[1], p[2], normal, &m, 0.0});
    power.push_back(y * ar * (m.doubleSided ? 2.0 : 1.0));
    power_ += m.emissive * (kPi * ar * (m.doubleSided ? 2.0 : 1.0));
    area.push_back(ar);
  };
  const std::vector<bool> instanced = scene.InstancedTriangles();
  for (uint32_t t = 0; t < scene.TriangleCount(); ++t)
    if (!instanced[t]) consider(-1, t, nullptr);
  for (size_t k = 0; k < scene.instances.size(); ++k) {
    const MeshInstance& m = scene.instances[k];
    for (uint32_t t = m.firstTriangle; t < m.firstTriangle + m.triangleCount; ++t) consider(int32_t(k), t, &m.toWorld);
  }
  double total = 0.0;
  for (double p : power) total += p;
  double run = 0.0;
  for (size_t k = 0; k < emitters_.size(); ++k) {
    run += power[k] / total;
    cdf_.push_back(run);
    emitters_[k].pdfArea = pdfArea_[Slot(emitters_[k].instance, emitters_[k].triangle)] = power[k] / total / area[k];
  }
  if (!cdf_.empty()) cdf_.back() = 1.0;
}

LightSample EmitterSampler::Sample(const LightSampleContext& at, Rng& rng) const {
  // The first entry of the cdf above u: by counting for a few emitters (no branch that goes
  // either way at random), by bisection for many.
  const double pick = rng.Uniform();
  size_t above;
  if (cdf_.size() <= 16) {
    above = 0;
    for (double c : cdf_) above += c <= pick;
  } else {
    above = size_t(std::upper_bound(cdf_.begin(), cdf_.end(), pick) - cdf_.begin());
  }
  const size_t k = std::min(cdf_.size() - 1, above);
  const Emitter& e = emitters_[k];
  // Uniform on the triangle: u = 1 − √r1 ... with barycentric (u, v) of p1 and p2.
  const double r1 = std::sqrt(rng.Uniform()), r2 = rng.Uniform();
  const double u = r1 * (1.0 - r2), v = r1 * r2;
  const Vec3 position = (1.0 - u - v) * e.a + u * e.b + v * e.c;
  LightSample s;
  Vec3 toLight = position - at.position;
  const double dist2 = glm::dot(toLight, toLight), dist = std::sqrt(dist2);
  toLight *= 1.0 / dist;
  const double cosLightSigned = -glm::dot(e.normal, toLight);
  s.towardLight = toLight;
  s.distance = dist;
  s.shadowDistance = dist * (1.0 - 1e-4);
  s.cosLight = e.material->doubleSided ? std::abs(cosLightSigned) : cosLightSigned;
  s.pdfAreaD2 = e.pdfArea * dist2;
  s.lit = s.cosLight > 0.0 && dist > at.minDistance;
  s.arrival = s.lit && glm::dot(at.normal, toLight) > 0.0 ? scene_.Emission(e.triangle, u, v) : e.material->emissive;
  return s;
}

double EmitterSampler::Pdf(const LightSampleContext& at, const Vec3& direction) const {
  double pdf = 0.0;
  for (const Emitter& e : emitters_) {
    // Möller and Trumbore's ray-triangle test.
    const Vec3 e1 = e.b - e.a, e2 = e.c - e.a, p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0) continue;
    const Vec3 s = at.position - e.a, q = glm::cross(s, e1);
    const double u = glm::dot(s, p) / det, v = glm::dot(direction, q) / det, t = glm::dot(e2, q) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || !(t > 0.0)) continue;
    pdf += e.pdfArea * t * t / std::abs(glm::dot(e.normal, direction));
  }
  return pdf;
}

Vec3 EmitterSampler::Power() const { return power_; }

}  // namespace probebake
