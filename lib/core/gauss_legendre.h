#pragma once
// Gauss–Legendre quadrature, and the product rule over the sphere built from it.
#include <utility>
#include <vector>

#include "probebake/core/math.h"

namespace probebake {

double LegendreP(int l, double t);  // P_l(t), by the three-term recurrence
// n nodes and weights on [a, b], exact for polynomials of degree < 2n.
std::vector<std::pair<double, double>> GaussLegendre(int n, double a, double b);

struct WeightedDirection {
  Vec3 direction;
  double weight;
};
// Gauss–Legendre in z times the midpoint rule in the azimuth: exact over the sphere for every
// polynomial in (x, y, z) of total degree ≤ degree. Weights sum to 4π.
std::vector<WeightedDirection> SphereProductRule(int degree);

}  // namespace probebake
