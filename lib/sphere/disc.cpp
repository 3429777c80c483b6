#include "probebake/sphere/disc.h"

#include <algorithm>
#include <array>

namespace probebake {
namespace {

// 8-point Gauss–Legendre on [0, 1]: nodes and weights.
constexpr std::array<double, 8> kGaussNodes = {0.0198550717512319, 0.1016667612931866, 0.2372337950418355, 0.4082826787521751,
                                               0.5917173212478249, 0.7627662049581645, 0.8983332387068134, 0.9801449282487681};
constexpr std::array<double, 8> kGaussWeights = {0.0506142681451881, 0.1111905172266872, 0.1568533229389436, 0.1813418916891810,
                                                 0.1813418916891810, 0.1568533229389436, 0.1111905172266872, 0.0506142681451881};

double IntegrateG(const Vec2& p0, const Vec2& e, double t0, double t1, DiscPotential g) {
  double sum = 0.0;
  for (size_t k = 0; k < kGaussNodes.size(); ++k) {
    const double t = t0 + (t1 - t0) * kGaussNodes[k];
    const Vec2 p = p0 + t * e;
    sum += kGaussWeights[k] * g(glm::dot(p, p));
  }
  return sum * (t1 - t0);
}

// ∮ over one edge P0 → P1 of G(r²)(a db − b da).
double EdgeIntegral(const Vec2& p0, const Vec2& p1, DiscPotential g) {
  const Vec2 e = p1 - p0;
  const double cross = p0.x * e.y - p0.y * e.x;
  if (cross == 0.0) return 0.0;
  // Split at the roots of |p0 + t e|² = 1 inside (0, 1): G has a kink there.
  double cuts[4] = {0.0, 0.0, 0.0, 1.0};
  int n = 1;
  const double qa = glm::dot(e, e), qb = 2.0 * glm::dot(p0, e), qc = glm::dot(p0, p0) - 1.0;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc > 0.0) {
    const double sq = std::sqrt(disc);
    for (double t : {(-qb - sq) / (2.0 * qa), (-qb + sq) / (2.0 * qa)})
      if (t > 0.0 && t < 1.0) cuts[n++] = t;
  }
  cuts[n++] = 1.0;
  double sum = 0.0;
  for (int k = 0; k + 1 < n; ++k) sum += IntegrateG(p0, e, cuts[k], cuts[k + 1], g);
  return cross * sum;
}

}  // namespace

double DiscTexelSolidAngle(int width, int height, int i, int j, DiscPotential potential) {
  const double a0 = 2.0 * i / width - 1.0, a1 = 2.0 * (i + 1) / width - 1.0;
  const double b1 = 1.0 - 2.0 * j / height, b0 = 1.0 - 2.0 * (j + 1) / height;
  // Counter-clockwise in (a, b), so the result is positive.
  const Vec2 c00{a0, b0}, c10{a1, b0}, c11{a1, b1}, c01{a0, b1};
  const double omega =
      EdgeIntegral(c00, c10, potential) + EdgeIntegral(c10, c11, potential) + EdgeIntegral(c11, c01, potential) + EdgeIntegral(c01, c00, potential);
  return std::max(0.0, omega);  // a texel wholly beyond the rim sums to 0 up to rounding
}

double DiscPolygonSolidAngle(const Vec2* ab, int n, DiscPotential potential) {
  double omega = 0.0;
  for (int k = 0; k < n; ++k) omega += EdgeIntegral(ab[k], ab[(k + 1) % n], potential);
  return omega;
}

bool DiscTexelInside(int width, int height, int i, int j) {
  const Vec2 ab = PixelToDisc(width, height, i + 0.5, j + 0.5);
  return glm::dot(ab, ab) <= 1.0;
}

}  // namespace probebake
