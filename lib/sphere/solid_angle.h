#pragma once
// Exact solid angles of planar polygons seen from the origin (their central projections onto the
// sphere are spherical polygons with great-circle edges).
#include "probebake/core/math.h"

namespace probebake {

// Van Oosterom & Strackee (1983): tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|).
// Signed: positive when a, b, c turn counter-clockwise seen from the origin. The vertices need not
// be normalised.
inline double TriangleSolidAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
  const double num = glm::dot(a, glm::cross(b, c));
  const double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
  return 2.0 * std::atan2(num, den);
}

// Signed solid angle of a polygon whose vertices lie in one plane (a fan of triangles from the first
// vertex; exact for any simple polygon in a plane not through the origin).
inline double PlanarPolygonSolidAngle(const Vec3* v, int n) {
  double omega = 0.0;
  for (int k = 1; k + 1 < n; ++k) omega += TriangleSolidAngle(v[0], v[k], v[k + 1]);
  return omega;
}

}  // namespace probebake
