#include "probebake/sphere/angular.h"

#include "probebake/sphere/disc.h"

namespace probebake {

Vec2 DirectionToAngular(const Vec3& d) {
  const double l = std::hypot(d.x, d.y);
  if (l <= 0.0) return d.z >= 0.0 ? Vec2{0.0, 0.0} : Vec2{1.0, 0.0};
  // acos(z) loses precision near the poles; atan2(l, z) is the same angle, well conditioned.
  const double s = std::atan2(l, d.z) / (kPi * l);
  return {d.x * s, d.y * s};
}

Vec3 AngularToDirection(const Vec2& ab) {
  const double r = std::min(1.0, std::hypot(ab.x, ab.y));
  if (r <= 0.0) return {0.0, 0.0, 1.0};
  const double phi = kPi * r;
  const double s = std::sin(phi) / std::hypot(ab.x, ab.y);
  return {ab.x * s, ab.y * s, std::cos(phi)};
}

// F(r) = ∫₀ʳ π sin(πρ) dρ = 1 − cos(πr); G = F / r² (limit π²/2 at 0), 2/r² beyond the rim.
double AngularPotential(double r2) {
  if (r2 > 1.0) return 2.0 / r2;
  if (r2 < 1e-12) return 0.5 * kPi * kPi;
  const double r = std::sqrt(r2);
  // 1 − cos(x) = 2 sin²(x/2), without cancellation for small x.
  const double h = std::sin(0.5 * kPi * r);
  return 2.0 * h * h / r2;
}

double AngularTexelSolidAngle(int width, int height, int i, int j) { return DiscTexelSolidAngle(width, height, i, j, AngularPotential); }

double AngularJacobian(int width, int height, double x, double y) {
  const Vec2 ab = PixelToDisc(width, height, x, y);
  const double r = std::hypot(ab.x, ab.y);
  if (r > 1.0) return 0.0;
  const double j = r < 1e-9 ? kPi * kPi : kPi * std::sin(kPi * r) / r;
  return j * (2.0 / width) * (2.0 / height);
}

}  // namespace probebake
