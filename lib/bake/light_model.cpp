#include "bake/light_model.h"

#include <algorithm>

namespace probebake {

double DistanceAttenuation(DistanceFalloff falloff, double d, double range) {
  switch (falloff) {
    case DistanceFalloff::InverseSquare: return 1.0 / (d * d);
    case DistanceFalloff::Linear: return 1.0 / d;
    case DistanceFalloff::None: return 1.0;
    case DistanceFalloff::Range: {
      if (range <= 0.0) return 1.0 / (d * d);
      const double r = d / range, window = std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
      return window / (d * d);
    }
  }
  return 0.0;
}

std::optional<DistanceFalloff> ParseDistanceFalloff(const std::string& name) {
  if (name == "inverse-square") return DistanceFalloff::InverseSquare;
  if (name == "linear") return DistanceFalloff::Linear;
  if (name == "none") return DistanceFalloff::None;
  if (name == "range") return DistanceFalloff::Range;
  return std::nullopt;
}

void BakeLight::Prepare() {
  cosInner = std::cos(light.innerConeAngle);
  cosOuter = std::cos(light.outerConeAngle);
  tanOuter = std::tan(light.outerConeAngle);
  prepared = true;
}

LightArrival ArriveFrom(const BakeLight& bl, const Vec3& x) {
  const Light& l = bl.light;
  LightArrival a;
  if (l.type == LightType::Directional) {
    a.towardLight = -l.direction;
    a.distance = INFINITY;
    a.illuminance = l.color * l.intensity;
    return a;
  }
  const Vec3 toLight = l.position - x;
  a.distance = glm::length(toLight);
  if (a.distance <= 0.0) return a;
  a.towardLight = toLight * (1.0 / a.distance);  // one division, not three
  const DistanceFalloff falloff = bl.settings.falloff ? *bl.settings.falloff : (l.range > 0 ? DistanceFalloff::Range : DistanceFalloff::InverseSquare);
  double scale = l.intensity * DistanceAttenuation(falloff, a.distance, l.range);
  Vec3 color = l.color;
  if (l.type == LightType::Spot) {
    const double cd = glm::dot(l.direction, -a.towardLight);  // cosine from the spot's axis
    const double cosOuter = bl.prepared ? bl.cosOuter : std::cos(l.outerConeAngle);
    const double cosInner = bl.prepared ? bl.cosInner : std::cos(l.innerConeAngle);
    if (bl.settings.spotFalloff == SpotFalloff::Gltf) {
      const double s = 1.0 / std::max(0.001, cosInner - cosOuter), o = -cosOuter * s;
      const double t = std::clamp(cd * s + o, 0.0, 1.0);
      scale *= t * t;
    } else {
      scale *= cd > cosOuter ? std::pow(cd, bl.settings.cosinePower) : 0.0;
    }
    if (bl.cookie && scale > 0.0) {
      // The cookie spans the outer cone: its corners at ±tan(outer) in the light's own x and y.
      const Vec3 v = -a.towardLight;
      const double z = glm::dot(v, l.direction), tanOuter = bl.prepared ? bl.tanOuter : std::tan(l.outerConeAngle);
      const double cu = glm::dot(v, l.right) / (z * tanOuter), cv = glm::dot(v, l.up) / (z * tanOuter);
      if (std::abs(cu) > 1.0 || std::abs(cv) > 1.0) {
        scale = 0.0;
      } else {
        float texel[4];
        bl.cookie->Sample({0.5 + 0.5 * cu, 0.5 - 0.5 * cv}, texel);
        color *= Vec3(texel[0], texel[1], texel[2]);
      }
    }
  }
  a.illuminance = color * scale;
  return a;
}

}  // namespace probebake
