#include "probebake/transport/light_model.h"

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

namespace {

DistanceFalloff FalloffInForce(const BakeLight& bl) {
  return bl.settings.falloff ? *bl.settings.falloff : (bl.light.range > 0 ? DistanceFalloff::Range : DistanceFalloff::InverseSquare);
}

}  // namespace

void BakeLight::Prepare() {
  falloff = FalloffInForce(*this);
  cosInner = std::cos(light.innerConeAngle);
  cosOuter = std::cos(light.outerConeAngle);
  tanOuter = std::tan(light.outerConeAngle);
  spotScale = 1.0 / std::max(0.001, cosInner - cosOuter);
  spotOffset = -cosOuter * spotScale;
  prepared = true;
}

LightArrival ArriveFrom(const BakeLight& given, const Vec3& x) {
  if (!given.prepared) {
    BakeLight prepared = given;
    prepared.Prepare();
    return ArriveFrom(prepared, x);
  }
  const BakeLight& bl = given;
  const Light& l = bl.light;
  LightArrival a;
  if (l.type == LightType::Directional) {
    a.towardLight = -l.direction;
    a.distance = INFINITY;
    a.illuminance = l.color * l.intensity;
    return a;
  }
  const Vec3 toLight = l.position - x;
  const double distance2 = glm::dot(toLight, toLight);
  if (!(distance2 > 0.0)) return a;
  const double inverseDistance = 1.0 / std::sqrt(distance2);  // one division, not four
  a.distance = distance2 * inverseDistance;
  a.towardLight = toLight * inverseDistance;
  double scale = l.intensity;
  Vec3 color = l.color;
  if (l.type == LightType::Spot) {
    const double cd = -glm::dot(l.direction, a.towardLight);  // cosine from the spot's axis
    if (bl.settings.spotFalloff == SpotFalloff::Gltf) {
      const double t = std::clamp(cd * bl.spotScale + bl.spotOffset, 0.0, 1.0);  // 0 outside the cone
      scale *= t * t;
    } else {
      scale *= cd > bl.cosOuter ? std::pow(cd, bl.settings.cosinePower) : 0.0;
    }
    if (bl.cookie && scale > 0.0) {
      // The cookie spans the outer cone: its corners at ±tan(outer) in the light's own x and y.
      const Vec3 v = -a.towardLight;
      const double zt = cd * bl.tanOuter;
      const double cu = glm::dot(v, l.right) / zt, cv = glm::dot(v, l.up) / zt;
      if (std::abs(cu) > 1.0 || std::abs(cv) > 1.0) return a;
      float texel[4];
      bl.cookie->Sample({0.5 + 0.5 * cu, 0.5 - 0.5 * cv}, texel);
      color *= Vec3(texel[0], texel[1], texel[2]);
    }
  }
  scale *= bl.falloff == DistanceFalloff::InverseSquare ? inverseDistance * inverseDistance : DistanceAttenuation(bl.falloff, a.distance, l.range);
  a.illuminance = color * scale;
  return a;
}

}  // namespace probebake
