#include "probebake/transport/light_spot.h"

#include "probebake/transport/light_point.h"

namespace probebake {

SpotLight::SpotLight(const BakeLight& l)
    : LightSource(LightKind::Delta, l.settings.contribution == LightContribution::All),
      light_(l.light),
      cone_(l.light.innerConeAngle, l.light.outerConeAngle, l.settings.cosinePower),
      spot_(SpotAttenuationOf(l.settings.spotFalloff)),
      attenuation_(DistanceAttenuationOf(l.Falloff())),
      cookie_(l.cookie) {}

LightSample SpotLight::Sample(const LightSampleContext& at, Rng&) const {
  LightSample s;
  TowardPoint toward;
  if (!toward.Reach(light_.position, at.position)) return s;
  s.towardLight = toward.direction;
  s.distance = toward.distance;
  s.shadowDistance = PunctualShadowDistance(s.distance);
  const double cd = -glm::dot(light_.direction, s.towardLight);  // cosine from the spot's axis
  double scale = light_.intensity;
  scale *= spot_(cd, cone_);
  Vec3 color = light_.color;
  if (cookie_ && scale > 0.0) {
    const Vec3 v = -s.towardLight;
    const double zt = cd * cone_.tanOuter;
    const double cu = glm::dot(v, light_.right) / zt, cv = glm::dot(v, light_.up) / zt;
    if (std::abs(cu) > 1.0 || std::abs(cv) > 1.0) return s;  // outside the cookie: dark
    float texel[4];
    cookie_->Sample({0.5 + 0.5 * cu, 0.5 - 0.5 * cv}, texel);
    color *= Vec3(texel[0], texel[1], texel[2]);
  }
  scale *= attenuation_(toward.distance, toward.inverseDistance, light_.range);
  s.arrival = color * scale;
  s.lit = s.arrival.x > 0 || s.arrival.y > 0 || s.arrival.z > 0;
  return s;
}

Vec3 SpotLight::Power() const {
  // The falloff integrated over cos θ by the midpoint rule (it is smooth inside the cone).
  const int steps = 1024;
  const double lo = std::min(cone_.cosOuter, 1.0), width = (1.0 - lo) / steps;
  double integral = 0.0;
  for (int k = 0; k < steps; ++k) integral += spot_(lo + (k + 0.5) * width, cone_) * width;
  return light_.color * (kTwoPi * light_.intensity * integral);
}

}  // namespace probebake
