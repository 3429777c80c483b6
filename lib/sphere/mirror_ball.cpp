#include "probebake/sphere/mirror_ball.h"

#include <algorithm>

#include "probebake/sphere/disc.h"

namespace probebake {

Vec2 DirectionToMirrorBall(const Vec3& d) {
  const double q = 2.0 * (1.0 + d.z);
  if (q <= 1e-300) {
    // −Z is the whole rim: pick the rim point in the direction of (x, y) when there is one.
    const double l = std::hypot(d.x, d.y);
    return l > 0.0 ? Vec2{d.x / l, d.y / l} : Vec2{1.0, 0.0};
  }
  const double s = 1.0 / std::sqrt(q);
  return {d.x * s, d.y * s};
}

Vec3 MirrorBallToDirection(const Vec2& ab) {
  const double r2 = std::min(1.0, glm::dot(ab, ab));
  const double nz = std::sqrt(1.0 - r2);
  return {2.0 * ab.x * nz, 2.0 * ab.y * nz, 2.0 * nz * nz - 1.0};
}

// F(r) = ∫₀ʳ 4ρ dρ = 2r², so G = 2 on the disc and 2/r² beyond it.
double MirrorBallPotential(double r2) { return r2 <= 1.0 ? 2.0 : 2.0 / r2; }

double MirrorBallTexelSolidAngle(int width, int height, int i, int j) {
  // A texel wholly inside the disc is exactly 4 × its area; only the rim needs the contour integral.
  const double a0 = 2.0 * i / width - 1.0, a1 = 2.0 * (i + 1) / width - 1.0;
  const double b0 = 1.0 - 2.0 * (j + 1) / height, b1 = 1.0 - 2.0 * j / height;
  const double fa = std::max(a0 * a0, a1 * a1), fb = std::max(b0 * b0, b1 * b1);
  if (fa + fb <= 1.0) return 4.0 * (a1 - a0) * (b1 - b0);
  return DiscTexelSolidAngle(width, height, i, j, MirrorBallPotential);
}

double MirrorBallJacobian(int width, int height, double x, double y) {
  const Vec2 ab = PixelToDisc(width, height, x, y);
  if (glm::dot(ab, ab) > 1.0) return 0.0;
  return 4.0 * (2.0 / width) * (2.0 / height);
}

}  // namespace probebake
