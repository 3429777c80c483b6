#pragma once
// Spherical harmonics as probebake defines them (CONVENTIONS.md "Spherical harmonics"), for the
// runtime: the real orthonormal basis without the Condon–Shortley phase, coefficient i = l(l+1)+m,
// polar axis +Z, in the glTF frame (+Y up); the raw coefficients are the radiance projection
// L_i = ∫ L(d) Y_i(d) dω, radiance in nits. The convention presets of `probes --convention` are
// undone here to raw, so that radiance and irradiance come out the same whatever the file's preset.
//   [1] R. Ramamoorthi, P. Hanrahan, "An Efficient Representation for Irradiance Environment
//       Maps", SIGGRAPH 2001: E(n) = Σ Â_l L_i Y_i(n), Â_0 = π, Â_1 = 2π/3, Â_2 = π/4, Â_3 = 0.
#include <array>
#include <optional>
#include <string_view>

namespace probebake::runtime {

using Vec3 = std::array<double, 3>;  // x, y, z in the glTF frame
using Rgb = std::array<double, 3>;

inline constexpr int kMaxShCoeffs = 16;

// RGB coefficients c[i] for i < count (4, 9 or 16).
struct ShCoeffs {
  int count = 0;
  std::array<Rgb, kMaxShCoeffs> c{};
};

// The presets of CONVENTIONS.md, by the names the probe file's "convention" uses.
enum class Convention { Raw, Three, Filament, Unity, Godot, Babylon, ExtIbl };
std::optional<Convention> ParseConvention(std::string_view name);
const char* ConventionName(Convention convention);

// Y_0 … Y_{coeffs−1} at the unit direction d, into y[] (coeffs 1, 4, 9 or 16).
void ShBasis(const Vec3& d, int coeffs, double* y);
// Â_l of [1] for l ≤ 3.
double CosineLobeBand(int l);
inline int ShBandOf(int i) { return i < 1 ? 0 : i < 4 ? 1 : i < 9 ? 2 : 3; }

// The factor f_i the preset stores coefficient i with: stored = f_i · L_i. Raw and three: 1;
// filament K_i Â_l/π; unity the same with the coefficients odd in x negated; godot 1/π; babylon
// CS_i Â_l/π and ext-ibl CS_i Â_l, both x negated (CS_i = (−1)^m; K_i the constant of Y_i's
// polynomial). Zero for band 3 of the presets scaled by Â_l.
double ConventionFactor(Convention convention, int i);
// Raw radiance coefficients from stored ones. Where the factor is 0 (band 3 of filament, unity,
// babylon, ext-ibl) the radiance is lost and the raw coefficient is set to 0.
ShCoeffs ToRaw(const ShCoeffs& stored, Convention convention);
// How many of `coeffs` stored coefficients a preset keeps recoverable (9 for a 16-coefficient
// file in a preset scaled by Â_l; otherwise all of them).
int RecoverableCoeffs(int coeffs, Convention convention);

// L(d) = Σ L_i Y_i(d), from raw coefficients; d need not be normalised (it is, here).
Rgb EvaluateRadiance(const ShCoeffs& raw, const Vec3& d);
// E(n) = Σ Â_l L_i Y_i(n) [1] eq. 7, from raw coefficients: irradiance in lux on a surface of
// normal n. A Lambertian surface of albedo ρ then leaves ρE/π nits.
Rgb EvaluateIrradiance(const ShCoeffs& raw, const Vec3& n);

}  // namespace probebake::runtime
