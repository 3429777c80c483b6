#pragma once
// Octahedral map, Cigolle et al. 2014 [1], CONVENTIONS.md "Octahedral", on the world (x, y, z)
// as they are, pole along z; uv = 0.5·p + 0.5 with p in [−1, 1]².
//   Encode: p = (x, y) / (|x| + |y| + |z|); if z < 0, p = (1 − |p.yx|) · signNotZero(p)
//   Decode: v = (p.x, p.y, 1 − |p.x| − |p.y|); if v.z < 0, v.xy = (1 − |v.yx|) · signNotZero(v.xy)
//
// [1] Cigolle, Donow, Evangelakos, Mara, McGuire, Meyer, "A Survey of Efficient Representations
//     for Independent Unit Vectors", JCGT 3(2), 2014.
//
// Decode is affine on each of 8 triangles (quadrant × inside/outside |p.x| + |p.y| = 1) onto a
// face of the octahedron |x| + |y| + |z| = 1, so a texel's exact solid angle is the solid angle of
// planar polygons seen from the origin: clip the texel to each triangle, map, and sum
// Van Oosterom–Strackee triangle solid angles. The point Jacobian is dω = dA_p / |v|³.
#include "probebake/core/math.h"

namespace probebake {

Vec2 DirectionToOctahedral(const Vec3& d);   // -> uv in [0, 1]²
Vec3 OctahedralToDirection(const Vec2& uv);  // normalised
// The unnormalised point on the octahedron |x| + |y| + |z| = 1 for p = 2·uv − 1 in [−1, 1]².
Vec3 OctahedronPoint(const Vec2& p);
double OctahedralTexelSolidAngle(int size, int i, int j);
double OctahedralJacobian(int size, double x, double y);

}  // namespace probebake
