#include "bake/emitters.h"

#include <algorithm>

namespace probebake {

EmitterSampler::EmitterSampler(const Scene& scene) : scene_(scene), pdfArea_(scene.TriangleCount(), 0.0) {
  std::vector<double> power, area;
  for (uint32_t t = 0; t < scene.TriangleCount(); ++t) {
    const Material& m = scene.materials[scene.triangleMaterial[t]];
    const double y = 0.2126 * m.emissive.x + 0.7152 * m.emissive.y + 0.0722 * m.emissive.z;
    if (!(y > 0.0)) continue;
    const Vec3& a = scene.positions[scene.indices[3 * t]];
    const Vec3& b = scene.positions[scene.indices[3 * t + 1]];
    const Vec3& c = scene.positions[scene.indices[3 * t + 2]];
    const double ar = 0.5 * glm::length(glm::cross(b - a, c - a));
    if (!(ar > 0.0)) continue;
    triangles_.push_back(t);
    power.push_back(y * ar * (m.doubleSided ? 2.0 : 1.0));
    area.push_back(ar);
  }
  double total = 0.0;
  for (double p : power) total += p;
  double run = 0.0;
  for (size_t k = 0; k < triangles_.size(); ++k) {
    run += power[k] / total;
    cdf_.push_back(run);
    pdfArea_[triangles_[k]] = power[k] / total / area[k];
  }
  if (!cdf_.empty()) cdf_.back() = 1.0;
}

EmitterSampler::Sample EmitterSampler::Draw(Rng& rng) const {
  const size_t k = std::min(cdf_.size() - 1, size_t(std::upper_bound(cdf_.begin(), cdf_.end(), rng.Uniform()) - cdf_.begin()));
  const uint32_t t = triangles_[k];
  // Uniform on the triangle: u = 1 − √r1 ... with barycentric (u, v) of p1 and p2.
  const double r1 = std::sqrt(rng.Uniform()), r2 = rng.Uniform();
  const double u = r1 * (1.0 - r2), v = r1 * r2;
  const Vec3& a = scene_.positions[scene_.indices[3 * t]];
  const Vec3& b = scene_.positions[scene_.indices[3 * t + 1]];
  const Vec3& c = scene_.positions[scene_.indices[3 * t + 2]];
  return {t, u, v, (1.0 - u - v) * a + u * b + v * c, pdfArea_[t]};
}

double EmitterSampler::PdfArea(uint32_t triangle) const { return pdfArea_[triangle]; }

}  // namespace probebake
