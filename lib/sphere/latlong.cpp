#include "probebake/sphere/latlong.h"

#include "probebake/core/fast_atan.h"

namespace probebake {

Vec2 DirectionToLatLong(const Vec3& d) {
  // acos(y) written as atan2(|xz|, y): the same angle for a unit d, better conditioned at the
  // poles, and scale-free, so d need not be normalised. FastAtan2 is good to 3e-9 rad.
  // Products by 1/2π and 1/π: a division on this hot path costs as much as the rest of it.
  constexpr double kInvTwoPi = 1.0 / kTwoPi, kOneOverPi = 1.0 / kPi;  // not core/math.h's kInvPi: the same bits are not guaranteed
  const double u = 0.5 + FastAtan2(d.z, d.x) * kInvTwoPi;
  const double v = FastAtan2(std::sqrt(d.x * d.x + d.z * d.z), d.y) * kOneOverPi;
  return {u, v};
}

Vec3 LatLongToDirection(const Vec2& uv) {
  const double phi = kTwoPi * (uv.x - 0.5);
  const double theta = kPi * uv.y;
  const double s = std::sin(theta);
  return {std::cos(phi) * s, std::cos(theta), std::sin(phi) * s};
}

double LatLongTexelSolidAngle(int width, int height, int row) {
  const double theta0 = kPi * row / height;
  const double theta1 = kPi * (row + 1) / height;
  return (kTwoPi / width) * (std::cos(theta0) - std::cos(theta1));
}

double LatLongJacobian(int width, int height, double y) { return (kTwoPi / width) * (kPi / height) * std::sin(kPi * y / height); }

}  // namespace probebake
