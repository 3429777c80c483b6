#include "probebake/transport/light_point.h"

namespace probebake {

PointLight::PointLight(const BakeLight& l)
    : LightSource(LightKind::Delta, l.settings.contribution == LightContribution::All),
      position_(l.light.position),
      color_(l.light.color),
      intensity_(l.light.intensity),
      range_(l.light.range),
      attenuation_(DistanceAttenuationOf(l.Falloff())) {}

LightSample PointLight::Sample(const LightSampleContext& at, Rng&) const {
  LightSample s;
  TowardPoint toward;
  if (!toward.Reach(position_, at.position)) return s;
  s.towardLight = toward.direction;
  s.distance = toward.distance;
  s.shadowDistance = PunctualShadowDistance(s.distance);
  double scale = intensity_;
  scale *= attenuation_(toward.distance, toward.inverseDistance, range_);
  s.arrival = color_ * scale;
  s.lit = s.arrival.x > 0 || s.arrival.y > 0 || s.arrival.z > 0;
  return s;
}

Vec3 PointLight::Power() const { return color_ * (4.0 * kPi * intensity_); }

}  // namespace probebake
