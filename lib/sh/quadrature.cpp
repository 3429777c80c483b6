#include "probebake/sh/quadrature.h"

#include <algorithm>

namespace probebake {
namespace {

std::vector<double> LatLongRowWeights(const SolidAngleTable& omega, int width, int height) {
  const double h = kPi / height, dphi = kTwoPi / width;
  std::vector<double> w(height);
  for (int j = 0; j < height; ++j) w[j] = omega.At(0, 0, j) * (1.0 + h * h / 24.0);
  // −(h²/24) Δφ F(pole) per column at each pole, spread over the K rows within 0.1 rad of it (at
  // most 16): the spread assumes F ≈ F(pole) there, good to (h²/24)(Kh)², and changes those
  // rows' weights by 1/(12K²).
  const int k = std::clamp(int(0.1 / h), 1, 16);
  double cap = 0.0;
  for (int j = 0; j < k; ++j) cap += omega.At(0, 0, j);
  const double poleTerm = h * h / 24.0 * dphi;
  for (int j = 0; j < k; ++j) {
    const double share = omega.At(0, 0, j) / cap;
    w[j] -= poleTerm * share;
    w[height - 1 - j] -= poleTerm * share;  // the map is symmetric about the equator
  }
  return w;
}

std::vector<double> CubeFaceWeights(const SolidAngleTable& omega, int n) {
  const double h = 2.0 / n;
  auto laplacianJ = [](double s, double t) {
    const double q = 1.0 + s * s + t * t;
    return -6.0 * std::pow(q, -2.5) + 15.0 * (s * s + t * t) * std::pow(q, -3.5);
  };
  // Outward normal derivative of J on the edge s = ±1 (or t = ±1) at the other coordinate u:
  // −3 (2 + u²)^(−5/2), the same on all four edges.
  auto edgeNormalJ = [](double u) { return -3.0 * std::pow(2.0 + u * u, -2.5); };
  std::vector<double> w(size_t(n) * n);
  double sum = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double s = (i + 0.5) * h - 1.0, t = (j + 0.5) * h - 1.0;
      double v = omega.At(0, i, j) - std::pow(h, 4) / 24.0 * laplacianJ(s, t);
      const double edge = std::pow(h, 3) / 24.0;
      if (i == 0 || i == n - 1) v += edge * edgeNormalJ(t);
      if (j == 0 || j == n - 1) v += edge * edgeNormalJ(s);
      w[size_t(j) * n + i] = v;
      sum += v;
    }
  for (double& v : w) v *= kFourPi / (6.0 * sum);  // the corrections sum to O(h⁴); exactly 4π
  return w;
}

}  // namespace

QuadratureWeights::QuadratureWeights(Layout layout, int width, int height) : kind_(Kind::SolidAngle), width_(width), omega_(layout, width, height) {
  if (layout == Layout::LatLong) {
    kind_ = Kind::PerRow;
    values_ = LatLongRowWeights(omega_, width, height);
  } else if (layout == Layout::Cube) {
    kind_ = Kind::PerFaceTexel;
    values_ = CubeFaceWeights(omega_, width);
  }
}

}  // namespace probebake
