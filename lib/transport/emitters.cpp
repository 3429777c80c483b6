#include "probebake/transport/emitters.h"

#include <algorithm>

namespace probebake {

EmitterSampler::EmitterSampler(const Scene& scene) : scene_(scene) {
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

EmitterSampler::Sample EmitterSampler::Draw(Rng& rng) const {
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
  return {e.instance, e.triangle, u, v, (1.0 - u - v) * e.a + u * e.b + v * e.c, e.normal, e.material, e.pdfArea};
}

double EmitterSampler::PdfArea(int32_t instance, uint32_t triangle) const { return pdfArea_[Slot(instance, triangle)]; }

}  // namespace probebake
