#include "probebake/transport/light_falloff.h"

#include <algorithm>
#include <cmath>

namespace probebake {
namespace {

double InverseSquare(double, double inverseDistance, double) { return inverseDistance * inverseDistance; }
double Linear(double d, double, double) { return 1.0 / d; }
double None(double, double, double) { return 1.0; }
// glTF's window, inverse-square where the light has no range.
double Range(double d, double, double range) {
  if (range <= 0.0) return 1.0 / (d * d);
  const double r = d / range, window = std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
  return window / (d * d);
}

struct DistanceFalloffRow {
  DistanceFalloff falloff;
  const char* name;
  DistanceAttenuationFunction attenuation;
};
// In the enum's order.
constexpr DistanceFalloffRow kDistanceFalloffs[] = {
    {DistanceFalloff::InverseSquare, "inverse-square", InverseSquare},
    {DistanceFalloff::Linear, "linear", Linear},
    {DistanceFalloff::None, "none", None},
    {DistanceFalloff::Range, "range", Range},
};

double GltfSpot(double cd, const SpotCone& cone) {
  const double t = std::clamp(cd * cone.scale + cone.offset, 0.0, 1.0);  // 0 outside the cone
  return t * t;
}
double CosinePowerSpot(double cd, const SpotCone& cone) { return cd > cone.cosOuter ? std::pow(cd, cone.cosinePower) : 0.0; }

// In the enum's order.
constexpr SpotAttenuationFunction kSpotFalloffs[] = {GltfSpot, CosinePowerSpot};

}  // namespace

DistanceAttenuationFunction DistanceAttenuationOf(DistanceFalloff falloff) { return kDistanceFalloffs[size_t(falloff)].attenuation; }

std::optional<DistanceFalloff> ParseDistanceFalloff(const std::string& name) {
  for (const DistanceFalloffRow& row : kDistanceFalloffs)
    if (name == row.name) return row.falloff;
  return std::nullopt;
}

std::string DistanceFalloffNames() {
  std::string names;
  const size_t n = std::size(kDistanceFalloffs);
  for (size_t k = 0; k < n; ++k) names += std::string(k == 0 ? "" : k + 1 == n ? " or " : ", ") + kDistanceFalloffs[k].name;
  return names;
}

SpotCone::SpotCone(double innerAngle, double outerAngle, double power)
    : cosInner(std::cos(innerAngle)), cosOuter(std::cos(outerAngle)), tanOuter(std::tan(outerAngle)), cosinePower(power) {
  scale = 1.0 / std::max(0.001, cosInner - cosOuter);
  offset = -cosOuter * scale;
}

SpotAttenuationFunction SpotAttenuationOf(SpotFalloff falloff) { return kSpotFalloffs[size_t(falloff)]; }

}  // namespace probebake
