#pragma once
// Mirror ball (a photo of a chrome sphere), CONVENTIONS.md: camera on +Z looking along −Z,
// image right = +X, up = +Y. With (a, b) the normalised disc coordinates and r² = a² + b²:
//   nz = sqrt(1 − r²),  d = (2a·nz, 2b·nz, 2nz² − 1)
//   inverse: a = x / sqrt(2(1 + z)), b = y / sqrt(2(1 + z))
// Centre = +Z, the whole rim = −Z (singular there).
// The map is equal-area: dω = 4 da db (the reflection doubles the normal's polar angle α, and
// sin 2α d(2α) dψ = 4 r dr dψ with r = sin α), so the disc's area π carries 4π.
#include "probebake/core/math.h"

namespace probebake {

Vec2 DirectionToMirrorBall(const Vec3& d);
Vec3 MirrorBallToDirection(const Vec2& ab);
double MirrorBallTexelSolidAngle(int width, int height, int i, int j);
// dω per unit pixel area (constant on the disc, 0 outside).
double MirrorBallJacobian(int width, int height, double x, double y);
// The contour potential G(r²) of sphere/disc.h for this map.
double MirrorBallPotential(double r2);

}  // namespace probebake
