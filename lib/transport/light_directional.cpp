#include "probebake/transport/light_directional.h"

namespace probebake {

DirectionalLight::DirectionalLight(const BakeLight& l, double sceneRadius)
    : LightSource(LightKind::Delta, l.settings.contribution == LightContribution::All),
      towardLight_(-l.light.direction),
      illuminance_(l.light.color * l.light.intensity),
      sceneRadius_(sceneRadius) {}

LightSample DirectionalLight::Sample(const LightSampleContext&, Rng&) const {
  LightSample s;
  s.towardLight = towardLight_;
  s.distance = s.shadowDistance = INFINITY;
  s.arrival = illuminance_;
  s.lit = illuminance_.x > 0 || illuminance_.y > 0 || illuminance_.z > 0;
  return s;
}

Vec3 DirectionalLight::Power() const { return illuminance_ * (kPi * sceneRadius_ * sceneRadius_); }

}  // namespace probebake
