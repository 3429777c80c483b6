#pragma once
// What the two disc layouts (mirror ball, angular map) share: CONVENTIONS.md "Mirror ball and
// angular map". Normalised image coordinates a = 2(i+0.5)/W − 1, b = 1 − 2(j+0.5)/H; texels
// whose centre has r > 1 are not part of the map.
//
// Exact texel solid angle. Both maps are radially symmetric with dω = J(r) da db, so with
// F(r) = ∫₀ʳ J(ρ) ρ dρ the solid-angle form is dF ∧ dψ = d(F dψ), and by Green's theorem
//   Ω(texel) = ∮_∂texel F(min(r, 1)) dψ = ∮ G(r²) (a db − b da),   G(r²) = F(min(r,1)) / r².
// Along a straight edge P0 + t·e the factor (a db − b da) is the constant P0 × e, so each edge is
// a 1-D integral of a smooth G, split where the edge crosses r = 1 and done by Gauss–Legendre.
// Clipping at r = 1 makes texels beyond the rim contribute nothing, so all texels sum to 4π.
#include "probebake/core/math.h"

namespace probebake {

// G(r²) = F(min(r, 1)) / r² for one disc layout.
using DiscPotential = double (*)(double r2);

double DiscTexelSolidAngle(int width, int height, int i, int j, DiscPotential potential);
// The signed solid angle (positive counter-clockwise in (a, b)) of the part of a polygon, given
// in normalised disc coordinates, that lies on the disc: the same contour integral, edge by edge.
double DiscPolygonSolidAngle(const Vec2* ab, int n, DiscPotential potential);

// Normalised disc coordinates of pixel coordinates (x, y) (texel centre at i + 0.5).
inline Vec2 PixelToDisc(int width, int height, double x, double y) { return {2.0 * x / width - 1.0, 1.0 - 2.0 * y / height}; }
inline Vec2 DiscToPixel(int width, int height, const Vec2& ab) { return {0.5 * (ab.x + 1.0) * width, 0.5 * (1.0 - ab.y) * height}; }
// True when texel (i, j)'s centre lies on the disc (r ≤ 1).
bool DiscTexelInside(int width, int height, int i, int j);

}  // namespace probebake
