#pragma once
// The real spherical-harmonic basis of ../shared/CONVENTIONS.md "Spherical harmonics":
// orthonormal, without the Condon–Shortley phase, coefficient i = l(l+1) + m, polar axis +Z
// (Y_2 = K·z), azimuth from +X towards +Y. Up to 16 coefficients (bands l ≤ 3) as polynomials in
// the unit direction; any band through the associated Legendre recurrence for the tests.
#include "probebake/core/math.h"

namespace probebake {

inline constexpr int kMaxShCoeffs = 16;

// 4, 9 or 16: the coefficient counts the CLI and the library accept.
inline bool IsShCoeffCount(int coeffs) { return coeffs == 4 || coeffs == 9 || coeffs == 16; }
inline int ShBandOf(int i) {  // l of coefficient i
  int l = 0;
  while ((l + 1) * (l + 1) <= i) ++l;
  return l;
}
inline int ShBandCount(int coeffs) { return ShBandOf(coeffs - 1) + 1; }

namespace sh_constants {
// K_lm for the polynomial forms; the exact expressions, not the rounded table.
inline const double kY00 = 0.5 / std::sqrt(kPi);
inline const double kY1 = std::sqrt(3.0 / (4.0 * kPi));
inline const double kY2a = 0.5 * std::sqrt(15.0 / kPi);           // xy, yz, xz
inline const double kY20 = 0.25 * std::sqrt(5.0 / kPi);           // 3z² − 1
inline const double kY22 = 0.25 * std::sqrt(15.0 / kPi);          // x² − y²
inline const double kY33 = 0.25 * std::sqrt(35.0 / (2.0 * kPi));  // y(3x² − y²), x(x² − 3y²)
inline const double kY32 = 0.5 * std::sqrt(105.0 / kPi);          // xyz
inline const double kY31 = 0.25 * std::sqrt(21.0 / (2.0 * kPi));  // y(5z² − 1), x(5z² − 1)
inline const double kY30 = 0.25 * std::sqrt(7.0 / kPi);           // z(5z² − 3)
inline const double kY32b = 0.25 * std::sqrt(105.0 / kPi);        // z(x² − y²)
}  // namespace sh_constants

// Y_0 … Y_{coeffs−1} at the unit direction d, written to y[]. Coeffs is 1, 4, 9 or 16.
inline void EvalShBasis(const Vec3& d, int coeffs, double* y) {
  using namespace sh_constants;
  const double x = d.x, yy = d.y, z = d.z;
  y[0] = kY00;
  if (coeffs <= 1) return;
  y[1] = kY1 * yy;
  y[2] = kY1 * z;
  y[3] = kY1 * x;
  if (coeffs <= 4) return;
  const double x2 = x * x, y2 = yy * yy, z2 = z * z;
  y[4] = kY2a * x * yy;
  y[5] = kY2a * yy * z;
  y[6] = kY20 * (3.0 * z2 - 1.0);
  y[7] = kY2a * x * z;
  y[8] = kY22 * (x2 - y2);
  if (coeffs <= 9) return;
  y[9] = kY33 * yy * (3.0 * x2 - y2);
  y[10] = kY32 * x * yy * z;
  y[11] = kY31 * yy * (5.0 * z2 - 1.0);
  y[12] = kY30 * z * (5.0 * z2 - 3.0);
  y[13] = kY31 * x * (5.0 * z2 - 1.0);
  y[14] = kY32b * z * (x2 - y2);
  y[15] = kY33 * x * (x2 - 3.0 * y2);
}

// Y_lm(d) for any l ≥ 0, |m| ≤ l, by the associated Legendre recurrence (slow; the reference the
// polynomials are tested against).
double ShBasisReference(int l, int m, const Vec3& d);

// Â_l of Ramamoorthi & Hanrahan 2001, the clamped-cosine kernel: E(n) = Σ Â_l L_i Y_i(n).
// π, 2π/3, π/4, then 0 for odd l ≥ 3 and closed form for even l.
double CosineLobeBand(int l);

}  // namespace probebake
