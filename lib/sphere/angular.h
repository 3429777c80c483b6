#pragma once
// Angular map (Debevec's light-probe format), CONVENTIONS.md: camera on +Z looking along −Z.
//   φ = π·r, ψ = atan2(b, a), d = (sin φ cos ψ, sin φ sin ψ, cos φ)
//   inverse: (a, b) = (x, y) · acos(z) / (π sqrt(x² + y²))
// Centre = +Z, rim = −Z; angle from the centre is linear in radius.
// dω = sin φ dφ dψ = π sin(πr)/r · da db.
#include "probebake/core/math.h"

namespace probebake {

Vec2 DirectionToAngular(const Vec3& d);
Vec3 AngularToDirection(const Vec2& ab);
double AngularTexelSolidAngle(int width, int height, int i, int j);
double AngularJacobian(int width, int height, double x, double y);
// The contour potential G(r²) of sphere/disc.h for this map.
double AngularPotential(double r2);

}  // namespace probebake
