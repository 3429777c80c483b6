#include "probebake/sh/basis.h"

#include <cstdlib>

namespace probebake {

double ShBasisReference(int l, int m, const Vec3& d) {
  const Vec3 n = glm::normalize(d);
  const double z = Clamp(n.z, -1.0, 1.0);
  const double phi = std::atan2(n.y, n.x);
  const int am = std::abs(m);
  // P_l^|m|(z) without the Condon–Shortley phase: P_m^m = (2m−1)!! (1 − z²)^(m/2), then upwards in l.
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  double pmm = 1.0;
  for (int k = 1; k <= am; ++k) pmm *= (2.0 * k - 1.0) * s;
  double p = pmm;
  if (l > am) {
    double prev = pmm, cur = z * (2.0 * am + 1.0) * pmm;
    for (int ll = am + 2; ll <= l; ++ll) {
      const double next = ((2.0 * ll - 1.0) * z * cur - (ll + am - 1.0) * prev) / (ll - am);
      prev = cur;
      cur = next;
    }
    p = cur;
  }
  // K_l^m = sqrt((2l + 1)/(4π) · (l − |m|)!/(l + |m|)!)
  double ratio = 1.0;
  for (int k = l - am + 1; k <= l + am; ++k) ratio /= k;
  const double k = std::sqrt((2.0 * l + 1.0) / kFourPi * ratio);
  if (m == 0) return k * p;
  return std::sqrt(2.0) * k * p * (m > 0 ? std::cos(am * phi) : std::sin(am * phi));
}

double CosineLobeBand(int l) {
  if (l == 0) return kPi;
  if (l == 1) return 2.0 * kPi / 3.0;
  if (l % 2 == 1) return 0.0;
  // Â_l = 2π (−1)^(l/2 − 1) / ((l + 2)(l − 1)) · l! / (2^l ((l/2)!)²)   (R&H 2001, eq. 8)
  double fact = 1.0;
  for (int k = 1; k <= l; ++k) fact *= k;
  double half = 1.0;
  for (int k = 1; k <= l / 2; ++k) half *= k;
  const double sign = (l / 2 - 1) % 2 == 0 ? 1.0 : -1.0;
  return kTwoPi * sign / ((l + 2.0) * (l - 1.0)) * fact / (std::pow(2.0, l) * half * half);
}

}  // namespace probebake
