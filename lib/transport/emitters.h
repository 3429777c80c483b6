#pragma once
// The emissive triangles as one light source: a triangle chosen in proportion to its emitted
// power (area × luminance of its emissive factor), then a point uniform on it. Without this a
// small bright lamp is found only by bounce rays, and a probe lit by it stays noisy for
// thousands of rays. The pdf is per unit area, turned into solid angle by the sample's
// pdfAreaD2 / cosLight (light_source.h); the integrator combines it with the bounce ray's hits of
// the same emitters (a LightKind::Surface) by the power heuristic, reading PdfArea at the hit.
#include <vector>

#include "probebake/core/random.h"
#include "probebake/scene/scene.h"
#include "probebake/transport/light_source.h"

namespace probebake {

class EmitterSampler final : public LightSource {
 public:
  explicit EmitterSampler(const Scene& scene);
  bool Empty() const { return emitters_.empty(); }

  // A point drawn by power (three numbers from rng: the triangle, then the point). Its arrival is
  // the emission there (the texture is read only where the point faces x and x faces it; the
  // emissive factor elsewhere) and lit says the light faces x from farther than at.minDistance.
  LightSample Sample(const LightSampleContext& at, Rng& rng) const override;
  // Every emissive triangle the ray from at along direction crosses, each by its own area pdf
  // (by brute force: the integrator reads PdfArea at the hit it already has instead).
  double Pdf(const LightSampleContext& at, const Vec3& direction) const override;
  Vec3 Power() const override;  // Σ π × emissive factor × area, twice for a double-sided one

  // The area pdf of a point on a placed triangle (0 for one that does not emit).
  double PdfArea(int32_t instance, uint32_t triangle) const { return pdfArea_[Slot(instance, triangle)]; }

 private:
  // A placed triangle's slot in pdfArea_: the stored triangle itself for a world-space one,
  // after the stored ones for each instance's.
  size_t Slot(int32_t instance, uint32_t triangle) const {
    return instance < 0 ? triangle : instanceSlot_[size_t(instance)] + (triangle - scene_.instances[size_t(instance)].firstTriangle);
  }
  struct Emitter {
    int32_t instance;
    uint32_t triangle;
    Vec3 a, b, c;  // world space
    Vec3 normal;   // the triangle's front normal in the world, as RayTracer gives it
    const Material* material;
    double pdfArea;
  };
  const Scene& scene_;
  std::vector<Emitter> emitters_;     // emissive placed triangles
  std::vector<double> cdf_;           // over emitters_, ending at 1
  std::vector<size_t> instanceSlot_;  // per instance: its first slot
  std::vector<double> pdfArea_;       // per slot: P(triangle) / area, 0 if dark
  Vec3 power_{0, 0, 0};
};

}  // namespace probebake
