#pragma once
// Lat-long (equirectangular) map, CONVENTIONS.md "Lat-long":
//   u = 0.5 + atan2(z, x) / 2π,  v = acos(y) / π   (v = 0 is the top row, +Y)
//   φ = 2π(u − 0.5), θ = πv, d = (cos φ sin θ, cos θ, sin φ sin θ)
// Image centre = +X, u = 0.75 = +Z, u = 0.25 = −Z (three.js equirectUv).
#include "probebake/core/math.h"

namespace probebake {

Vec2 DirectionToLatLong(const Vec3& d);  // d need not be normalised
Vec3 LatLongToDirection(const Vec2& uv);

// Exact solid angle of any texel of row j in a W×H map: (2π/W)(cos θ0 − cos θ1).
double LatLongTexelSolidAngle(int width, int height, int row);

// dω per unit pixel area at pixel coordinates (x, y): (2π/W)(π/H) sin θ.
double LatLongJacobian(int width, int height, double y);

}  // namespace probebake
