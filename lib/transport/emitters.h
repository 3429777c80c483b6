#pragma once
// Next-event estimation for emissive surfaces: a triangle chosen in proportion to its emitted
// power (area × luminance of its emissive factor), then a point uniform on it. Without this a
// small bright lamp is found only by bounce rays, and a probe lit by it stays noisy for
// thousands of rays. The pdf is per unit area; the integrator turns it into solid angle and
// combines it with the bounce ray's hits of the same emitters by multiple importance sampling.
#include <optional>
#include <vector>

#include "probebake/core/random.h"
#include "probebake/scene/scene.h"

namespace probebake {

class EmitterSampler {
 public:
  explicit EmitterSampler(const Scene& scene);
  bool Empty() const { return emitters_.empty(); }

  struct Sample {
    int32_t instance;  // as RayHit has them: −1 for a world-space triangle
    uint32_t triangle;
    double u, v;  // barycentric, as RayHit has them
    Vec3 position;
    Vec3 normal;  // the triangle's front normal in the world, as RayTracer gives it
    const Material* material;
    double pdfArea;  // per unit area
  };
  Sample Draw(Rng& rng) const;
  // The area pdf of a point on a placed triangle (0 for one that does not emit).
  double PdfArea(int32_t instance, uint32_t triangle) const;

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
    Vec3 normal;
    const Material* material;
    double pdfArea;
  };
  const Scene& scene_;
  std::vector<Emitter> emitters_;     // emissive placed triangles
  std::vector<double> cdf_;           // over emitters_, ending at 1
  std::vector<size_t> instanceSlot_;  // per instance: its first slot
  std::vector<double> pdfArea_;       // per slot: P(triangle) / area, 0 if dark
};

}  // namespace probebake
