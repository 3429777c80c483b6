#include "probebake/runtime/sh.h"

#include <cmath>

namespace probebake::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;

// K_i of Y_i = K_i · (polynomial in x, y, z): the exact expressions of CONVENTIONS.md.
double PolynomialConstant(int i) {
  static const double k00 = 0.5 / std::sqrt(kPi), k1 = std::sqrt(3.0 / (4.0 * kPi)), k2a = 0.5 * std::sqrt(15.0 / kPi),
                      k20 = 0.25 * std::sqrt(5.0 / kPi), k22 = 0.25 * std::sqrt(15.0 / kPi), k33 = 0.25 * std::sqrt(35.0 / (2.0 * kPi)),
                      k32 = 0.5 * std::sqrt(105.0 / kPi), k31 = 0.25 * std::sqrt(21.0 / (2.0 * kPi)), k30 = 0.25 * std::sqrt(7.0 / kPi),
                      k32b = 0.25 * std::sqrt(105.0 / kPi);
  static const double k[kMaxShCoeffs] = {k00, k1, k1, k1, k2a, k2a, k20, k2a, k22, k33, k32, k31, k30, k31, k32b, k33};
  return k[i];
}

// Negating x negates the coefficients odd in x; CS_i = (−1)^m negates odd m.
bool OddInX(int i) { return i == 3 || i == 4 || i == 7 || i == 10 || i == 13 || i == 15; }
bool OddM(int i) {
  const int l = ShBandOf(i), m = i - l * (l + 1);
  return m % 2 != 0;
}

}  // namespace

std::optional<Convention> ParseConvention(std::string_view name) {
  for (Convention c :
       {Convention::Raw, Convention::Three, Convention::Filament, Convention::Unity, Convention::Godot, Convention::Babylon, Convention::ExtIbl})
    if (name == ConventionName(c)) return c;
  return std::nullopt;
}

const char* ConventionName(Convention convention) {
  switch (convention) {
    case Convention::Raw: return "raw";
    case Convention::Three: return "three";
    case Convention::Filament: return "filament";
    case Convention::Unity: return "unity";
    case Convention::Godot: return "godot";
    case Convention::Babylon: return "babylon";
    case Convention::ExtIbl: return "ext-ibl";
  }
  return "?";
}

void ShBasis(const Vec3& d, int coeffs, double* y) {
  const double x = d[0], yy = d[1], z = d[2];
  y[0] = PolynomialConstant(0);
  if (coeffs <= 1) return;
  y[1] = PolynomialConstant(1) * yy;
  y[2] = PolynomialConstant(2) * z;
  y[3] = PolynomialConstant(3) * x;
  if (coeffs <= 4) return;
  const double x2 = x * x, y2 = yy * yy, z2 = z * z;
  y[4] = PolynomialConstant(4) * x * yy;
  y[5] = PolynomialConstant(5) * yy * z;
  y[6] = PolynomialConstant(6) * (3.0 * z2 - 1.0);
  y[7] = PolynomialConstant(7) * x * z;
  y[8] = PolynomialConstant(8) * (x2 - y2);
  if (coeffs <= 9) return;
  y[9] = PolynomialConstant(9) * yy * (3.0 * x2 - y2);
  y[10] = PolynomialConstant(10) * x * yy * z;
  y[11] = PolynomialConstant(11) * yy * (5.0 * z2 - 1.0);
  y[12] = PolynomialConstant(12) * z * (5.0 * z2 - 3.0);
  y[13] = PolynomialConstant(13) * x * (5.0 * z2 - 1.0);
  y[14] = PolynomialConstant(14) * z * (x2 - y2);
  y[15] = PolynomialConstant(15) * x * (x2 - 3.0 * y2);
}

double CosineLobeBand(int l) {
  static const double a[4] = {kPi, 2.0 * kPi / 3.0, kPi / 4.0, 0.0};
  return l >= 0 && l < 4 ? a[l] : 0.0;
}

double ConventionFactor(Convention convention, int i) {
  const double a = CosineLobeBand(ShBandOf(i));
  const double x = OddInX(i) ? -1.0 : 1.0, cs = OddM(i) ? -1.0 : 1.0;
  switch (convention) {
    case Convention::Raw:
    case Convention::Three: return 1.0;
    case Convention::Filament: return PolynomialConstant(i) * a / kPi;
    case Convention::Unity: return PolynomialConstant(i) * a / kPi * x;
    case Convention::Godot: return 1.0 / kPi;
    case Convention::Babylon: return a / kPi * cs * x;
    case Convention::ExtIbl: return a * cs * x;
  }
  return 1.0;
}

ShCoeffs ToRaw(const ShCoeffs& stored, Convention convention) {
  ShCoeffs raw;
  raw.count = stored.count;
  for (int i = 0; i < stored.count; ++i) {
    const double f = ConventionFactor(convention, i);
    for (int ch = 0; ch < 3; ++ch) raw.c[i][ch] = f == 0.0 ? 0.0 : stored.c[i][ch] / f;
  }
  return raw;
}

int RecoverableCoeffs(int coeffs, Convention convention) {
  int n = 0;
  while (n < coeffs && ConventionFactor(convention, n) != 0.0) ++n;
  return n;
}

namespace {
Rgb Evaluate(const ShCoeffs& sh, const Vec3& d, bool irradiance) {
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const Vec3 n = len > 0 ? Vec3{d[0] / len, d[1] / len, d[2] / len} : Vec3{0, 0, 1};
  double y[kMaxShCoeffs];
  const int count = sh.count < 0 ? 0 : sh.count > kMaxShCoeffs ? kMaxShCoeffs : sh.count;
  ShBasis(n, count < 1 ? 1 : count, y);
  Rgb v{0, 0, 0};
  for (int i = 0; i < count; ++i) {
    const double w = irradiance ? CosineLobeBand(ShBandOf(i)) * y[i] : y[i];
    for (int ch = 0; ch < 3; ++ch) v[ch] += sh.c[i][ch] * w;
  }
  return v;
}
}  // namespace

Rgb EvaluateRadiance(const ShCoeffs& raw, const Vec3& d) { return Evaluate(raw, d, false); }
Rgb EvaluateIrradiance(const ShCoeffs& raw, const Vec3& n) { return Evaluate(raw, n, true); }

}  // namespace probebake::runtime
