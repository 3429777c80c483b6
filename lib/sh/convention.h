#pragma once
// The convention presets of CONVENTIONS.md: how each consumer wants the raw radiance projection
// L_i stored so that its own shader formula gives irradiance.
//   raw       L_i
//   three     L_i                         three.js SphericalHarmonics3.getIrradianceAt(n) = E(n)
//   filament  L_i K_i Â_l / π              the polynomial form of `cmgen --sh-shader`: E(n)/π
//   unity     filament's, x negated        ShadeSH9 (and the packed unity_SHAr … unity_SHC): E(n)/π
//   godot     L_i / π                      Ramamoorthi–Hanrahan's formula: E(n)/π
//   babylon   CS_i Â_l L_i / π, x negated  Babylon's SphericalHarmonics: E(n)/π
//   ext-ibl   CS_i Â_l L_i, x negated      glTF EXT_lights_image_based.irradianceCoefficients: E(n)
// K_i is the constant of the polynomial form of Y_i (basis.h), CS_i = (−1)^m, "x negated" flips
// the coefficients odd in x. Unity is left-handed with x mirrored; so is Babylon.js as its glTF
// loader places a glTF scene (a node at glTF (1, 2, 3) lands at (−1, 2, 3):
// tests/cli/babylon_ibl.cjs asks Babylon itself). CONVENTIONS.md says "z negated" for babylon and ext-ibl,
// which turns the lighting half a turn about y against the scene in Babylon: see README.
#include <optional>
#include <string>
#include <vector>

#include "probebake/sh/coeffs.h"

namespace probebake {

enum class ShConvention { Raw, Three, Filament, Unity, Godot, Babylon, ExtIbl };
std::optional<ShConvention> ParseShConvention(const std::string& name);
const char* ShConventionName(ShConvention convention);
std::string ShConventionNames();  // "raw, three, ..."

// The stored values for coefficient i, from raw radiance coefficients.
ShCoeffs ToConvention(const ShCoeffs& raw, ShConvention convention);

// Unity's packed shader constants unity_SHAr, SHAg, SHAb, SHBr, SHBg, SHBb, SHC (each a float4),
// from `unity` coefficients (at least 9).
std::array<std::array<double, 4>, 7> UnityPackedConstants(const ShCoeffs& unity);

// K_i: Y_i(d) = K_i · (the polynomial of coefficient i).
double ShPolynomialConstant(int i);

}  // namespace probebake
