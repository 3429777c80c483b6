#include "probebake/sh/convention.h"

#include "probebake/core/error.h"

namespace probebake {
namespace {

constexpr ShConvention kAll[] = {ShConvention::Raw,   ShConvention::Three,   ShConvention::Filament, ShConvention::Unity,
                                 ShConvention::Godot, ShConvention::Babylon, ShConvention::ExtIbl};

bool OddInX(int i) { return i == 3 || i == 4 || i == 7 || i == 10 || i == 13 || i == 15; }
bool OddM(int i) {
  const int l = ShBandOf(i), m = i - l * (l + 1);
  return m % 2 != 0;
}

}  // namespace

std::optional<ShConvention> ParseShConvention(const std::string& name) {
  for (ShConvention c : kAll)
    if (name == ShConventionName(c)) return c;
  return std::nullopt;
}

const char* ShConventionName(ShConvention convention) {
  switch (convention) {
    case ShConvention::Raw: return "raw";
    case ShConvention::Three: return "three";
    case ShConvention::Filament: return "filament";
    case ShConvention::Unity: return "unity";
    case ShConvention::Godot: return "godot";
    case ShConvention::Babylon: return "babylon";
    case ShConvention::ExtIbl: return "ext-ibl";
  }
  return "?";
}

std::string ShConventionNames() {
  std::string s;
  for (ShConvention c : kAll) s += (s.empty() ? "" : ", ") + std::string(ShConventionName(c));
  return s;
}

double ShPolynomialConstant(int i) {
  using namespace sh_constants;
  static const double k[kMaxShCoeffs] = {kY00, kY1, kY1, kY1, kY2a, kY2a, kY20, kY2a, kY22, kY33, kY32, kY31, kY30, kY31, kY32b, kY33};
  return k[i];
}

ShCoeffs ToConvention(const ShCoeffs& raw, ShConvention convention) {
  ShCoeffs out = raw;
  for (int i = 0; i < raw.count; ++i) {
    const double a = CosineLobeBand(ShBandOf(i));
    double f = 1.0;
    switch (convention) {
      case ShConvention::Raw:
      case ShConvention::Three: break;
      case ShConvention::Filament: f = ShPolynomialConstant(i) * a / kPi; break;
      case ShConvention::Unity: f = ShPolynomialConstant(i) * a / kPi * (OddInX(i) ? -1.0 : 1.0); break;
      case ShConvention::Godot: f = 1.0 / kPi; break;
      case ShConvention::Babylon: f = a / kPi * (OddM(i) ? -1.0 : 1.0) * (OddInX(i) ? -1.0 : 1.0); break;
      case ShConvention::ExtIbl: f = a * (OddM(i) ? -1.0 : 1.0) * (OddInX(i) ? -1.0 : 1.0); break;
    }
    for (double& v : out.c[i]) v *= f;
  }
  return out;
}

std::array<std::array<double, 4>, 7> UnityPackedConstants(const ShCoeffs& u) {
  PROBEBAKE_CHECK(u.count >= 9, "Unity's packed SH constants need 9 coefficients");
  // ShadeSH9: dot(SHA, (n, 1)) + dot(SHB, n.xyzz * n.yzzx) + SHC.rgb · (x² − y²), so the constant
  // term absorbs the −1 of 3z² − 1 and SHB's z² term carries its 3.
  std::array<std::array<double, 4>, 7> p{};
  for (int ch = 0; ch < 3; ++ch) {
    p[ch] = {u.c[3][ch], u.c[1][ch], u.c[2][ch], u.c[0][ch] - u.c[6][ch]};
    p[3 + ch] = {u.c[4][ch], u.c[5][ch], 3.0 * u.c[6][ch], u.c[7][ch]};
    p[6][ch] = u.c[8][ch];
  }
  p[6][3] = 1.0;
  return p;
}

}  // namespace probebake
