#include "probebake/core/gauss_legendre.h"

namespace probebake {

double LegendreP(int l, double t) {
  double p0 = 1, p1 = t;
  if (l == 0) return p0;
  for (int k = 2; k <= l; ++k) {
    const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

std::vector<std::pair<double, double>> GaussLegendre(int n, double a, double b) {
  std::vector<std::pair<double, double>> out;
  auto derivative = [n](double x) { return n * (x * LegendreP(n, x) - LegendreP(n - 1, x)) / (x * x - 1); };
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));  // Tricomi's first guess, then Newton
    for (int it = 0; it < 100; ++it) {
      const double dx = LegendreP(n, x) / derivative(x);
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double dp = derivative(x);
    out.push_back({0.5 * (a + b) + 0.5 * (b - a) * x, 0.5 * (b - a) * 2 / ((1 - x * x) * dp * dp)});
  }
  return out;
}

std::vector<WeightedDirection> SphereProductRule(int degree) {
  const int nz = degree / 2 + 1, nphi = degree + 1;
  std::vector<WeightedDirection> rule;
  for (const auto& [z, w] : GaussLegendre(nz, -1.0, 1.0))
    for (int k = 0; k < nphi; ++k) {
      const double phi = kTwoPi * (k + 0.5) / nphi, s = std::sqrt(1 - z * z);
      rule.push_back({{s * std::cos(phi), s * std::sin(phi), z}, w * kTwoPi / nphi});
    }
  return rule;
}

}  // namespace probebake
