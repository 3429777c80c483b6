#pragma once
// glTF's point light: I candela in every direction from a point, with the bake description's
// distance falloff (light_falloff.h).
#include "probebake/transport/light_falloff.h"
#include "probebake/transport/light_model.h"
#include "probebake/transport/light_source.h"

namespace probebake {

// From x towards a light at `position`: the direction, the distance and 1/d, from one square root
// and one division (not four). False where x is at the light.
struct TowardPoint {
  Vec3 direction{0, 1, 0};
  double distance = 0, inverseDistance = 0;
  bool Reach(const Vec3& position, const Vec3& x) {
    const Vec3 toLight = position - x;
    const double distance2 = glm::dot(toLight, toLight);
    if (!(distance2 > 0.0)) return false;
    inverseDistance = 1.0 / std::sqrt(distance2);
    distance = distance2 * inverseDistance;
    direction = toLight * inverseDistance;
    return true;
  }
};

// The shadow ray's length towards a punctual light at `distance`: just short of it.
inline double PunctualShadowDistance(double distance) { return std::isinf(distance) ? INFINITY : distance * (1.0 - 1e-6); }

class PointLight final : public LightSource {
 public:
  explicit PointLight(const BakeLight& light);
  LightSample Sample(const LightSampleContext& at, Rng& rng) const override;
  double Pdf(const LightSampleContext&, const Vec3&) const override { return 0.0; }
  Vec3 Power() const override;  // 4π I

 private:
  Vec3 position_, color_;
  double intensity_, range_;
  DistanceAttenuationFunction attenuation_;
};

}  // namespace probebake
