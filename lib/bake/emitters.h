#pragma once
// Next-event estimation for emissive surfaces: a triangle chosen in proportion to its emitted
// power (area × luminance of its emissive factor), then a point uniform on it. Without this a
// small bright lamp is found only by bounce rays, and a probe lit by it stays noisy for
// thousands of rays. The pdf is per unit area; the integrator turns it into solid angle and
// combines it with the bounce ray's hits of the same emitters by multiple importance sampling.
#include <optional>
#include <vector>

#include "core/random.h"
#include "scene/scene.h"

namespace probebake {

class EmitterSampler {
 public:
  explicit EmitterSampler(const Scene& scene);
  bool Empty() const { return triangles_.empty(); }

  struct Sample {
    uint32_t triangle;
    double u, v;           // barycentric, as RayHit has them
    Vec3 position;
    double pdfArea;        // per unit area
  };
  Sample Draw(Rng& rng) const;
  // The area pdf of a point on `triangle` (0 for a triangle that does not emit).
  double PdfArea(uint32_t triangle) const;

 private:
  const Scene& scene_;
  std::vector<uint32_t> triangles_;  // emissive ones
  std::vector<double> cdf_;          // over triangles_, ending at 1
  std::vector<double> pdfArea_;      // per scene triangle: P(triangle) / area, 0 if dark
};

}  // namespace probebake
