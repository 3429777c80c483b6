#pragma once
// The exact integral ∫ L dω of a lat-long map, each texel constant over its own solid angle, over
// every texel of a cube: the conservative remap (conservative_remap.h) of the most common job,
// lat-long → cube, without cutting any texel. By Green's theorem in the map's chart (φ, θ), with
//   G(φ, θ) = ∫_0^θ L(φ, θ') sin θ' dθ'   (a column's integral down from the north pole),
// the integral over a region is ±∮ G dφ round its outline. A cube texel's edges are great-circle
// arcs, along which cot θ = g(φ) = R cos(φ − φe); where the arc runs through map texel (column c,
// row r), G = P_rc + L_rc (cos θ_r − cos θ(φ)) with P_rc the column's integral above row r, and
//   ∫ cos θ(φ) dφ = asin(R sin(φ − φe) / √(1 + R²))
// in closed form. So an edge's integral is exact up to rounding, one asin per column or row
// boundary it crosses. Meridian edges (every vertical edge of the four side faces) add nothing.
// Each edge is integrated once and shared by the two texels on its sides, so the texels' integrals
// add up to the map's ∫ L dω by construction: energy is conserved to rounding. The texels touching
// the south pole, where G is a column's whole integral, close their outlines along the pole row.
//
// Deterministic: every edge and texel is computed on its own, in parallel, with no reduction.
#include <vector>

#include "probebake/sphere/env_map.h"

namespace probebake {

// Writes the exact mean of `latlong` over every texel of `cube` (R, G, B; alpha 1): its ∫ L dω over
// its solid angle, both by the same contour. With `solidAngles`, also that solid angle of texel
// (face · N + y) · N + x (its exact solid angle to rounding; for the tests).
void LatLongOverCube(const EnvMap& latlong, EnvMap& cube, std::vector<double>* solidAngles = nullptr);

}  // namespace probebake
