#include "probebake/sphere/octahedral.h"

#include <array>

#include "probebake/sphere/solid_angle.h"

namespace probebake {

Vec2 DirectionToOctahedral(const Vec3& d) {
  const double l1 = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
  Vec2 p{d.x / l1, d.y / l1};
  if (d.z < 0.0) p = Vec2{(1.0 - std::abs(p.y)) * SignNotZero(p.x), (1.0 - std::abs(p.x)) * SignNotZero(p.y)};
  return 0.5 * p + 0.5;
}

Vec3 OctahedronPoint(const Vec2& p) {
  Vec3 v{p.x, p.y, 1.0 - std::abs(p.x) - std::abs(p.y)};
  if (v.z < 0.0) {
    const double x = v.x;
    v.x = (1.0 - std::abs(v.y)) * SignNotZero(x);
    v.y = (1.0 - std::abs(x)) * SignNotZero(v.y);
  }
  return v;
}

Vec3 OctahedralToDirection(const Vec2& uv) { return glm::normalize(OctahedronPoint(2.0 * uv - 1.0)); }

namespace {

// A convex polygon; clipping a square by three half-planes leaves at most 7 vertices.
struct Polygon {
  std::array<Vec2, 8> v;
  int n = 0;
  void Push(const Vec2& p) { v[n++] = p; }
};

// Sutherland–Hodgman: keep the part of `poly` where n·p ≤ c.
Polygon ClipHalfPlane(const Polygon& poly, const Vec2& n, double c) {
  Polygon out;
  for (int k = 0; k < poly.n; ++k) {
    const Vec2& a = poly.v[k];
    const Vec2& b = poly.v[(k + 1) % poly.n];
    const double da = glm::dot(n, a) - c, db = glm::dot(n, b) - c;
    if (da <= 0.0) out.Push(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) out.Push(a + (da / (da - db)) * (b - a));
  }
  return out;
}

}  // namespace

double OctahedralTexelSolidAngle(int size, int i, int j) {
  const double x0 = 2.0 * i / size - 1.0, x1 = 2.0 * (i + 1) / size - 1.0;
  const double y0 = 2.0 * j / size - 1.0, y1 = 2.0 * (j + 1) / size - 1.0;
  Polygon texel;
  for (const Vec2& p : {Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}, Vec2{x0, y1}}) texel.Push(p);
  double total = 0.0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      // The quadrant sx·x ≥ 0, sy·y ≥ 0 ...
      Polygon quad = ClipHalfPlane(ClipHalfPlane(texel, {-sx, 0.0}, 0.0), {0.0, -sy}, 0.0);
      if (quad.n < 3) continue;
      // ... split by the diagonal sx·x + sy·y = 1 into the z ≥ 0 and z < 0 triangles.
      for (double side : {1.0, -1.0}) {
        const Polygon piece = ClipHalfPlane(quad, side * Vec2{sx, sy}, side);
        if (piece.n < 3) continue;
        std::array<Vec3, 8> v;
        for (int k = 0; k < piece.n; ++k) v[k] = OctahedronPoint(piece.v[k]);
        total += std::abs(PlanarPolygonSolidAngle(v.data(), piece.n));
      }
    }
  return total;
}

double OctahedralJacobian(int size, double x, double y) {
  const Vec3 v = OctahedronPoint({2.0 * x / size - 1.0, 2.0 * y / size - 1.0});
  const double l = glm::length(v);
  const double texel = 2.0 / size;
  return texel * texel / (l * l * l);
}

}  // namespace probebake
