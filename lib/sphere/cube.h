#pragma once
// Cube map faces, CONVENTIONS.md "Cube map" (the OpenGL / Vulkan / D3D / KTX2 "rd" rule).
//
//            +----+
//            | +Y |
//       +----+----+----+----+
//       | −X | +Z | +X | −Z |      (the hcross atlas; faces as stored)
//       +----+----+----+----+
//            | −Y |
//            +----+
//
// Face texel (s, t) in [0, 1]², s to the right, t downward; sc = 2s − 1, tc = 2t − 1:
//   +X ( 1, −tc, −sc)   −X (−1, −tc,  sc)   +Y (sc,  1,  tc)
//   −Y (sc, −1, −tc)    +Z (sc, −tc,  1)    −Z (−sc, −tc, −1)
// The cube frame is the world frame: no mirroring.
#include <cmath>
#include <cstdint>

#include "probebake/core/math.h"

namespace probebake {

enum class CubeFace : uint8_t { PosX, NegX, PosY, NegY, PosZ, NegZ };
inline constexpr int kCubeFaceCount = 6;

struct CubeAddress {
  CubeFace face;
  double s, t;  // [0, 1] on the face
};

// Major-axis rule; ties go to x, then y, then z. Inline: the prefilter calls it for every tap.
inline CubeAddress DirectionToCube(const Vec3& d) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  CubeFace face;
  double sc, tc, ma;
  if (ax >= ay && ax >= az) {
    ma = ax;
    if (d.x >= 0) {
      face = CubeFace::PosX;
      sc = -d.z;
      tc = -d.y;
    } else {
      face = CubeFace::NegX;
      sc = d.z;
      tc = -d.y;
    }
  } else if (ay >= az) {
    ma = ay;
    if (d.y >= 0) {
      face = CubeFace::PosY;
      sc = d.x;
      tc = d.z;
    } else {
      face = CubeFace::NegY;
      sc = d.x;
      tc = -d.z;
    }
  } else {
    ma = az;
    if (d.z >= 0) {
      face = CubeFace::PosZ;
      sc = d.x;
      tc = -d.y;
    } else {
      face = CubeFace::NegZ;
      sc = -d.x;
      tc = -d.y;
    }
  }
  if (ma == 0.0) return {CubeFace::PosX, 0.5, 0.5};  // the zero vector: any answer, but a defined one
  const double half = 0.5 / ma;                      // one division, not two
  return {face, sc * half + 0.5, tc * half + 0.5};
}

// Not normalised: the point on the unit cube (s, t may lie outside [0, 1]: the face plane extended).
Vec3 CubeToDirection(CubeFace face, double s, double t);

// Exact texel solid angle from the corners (x0, y0)–(x1, y1) in [−1, 1]²:
//   A(x, y) = atan2(x·y, sqrt(x² + y² + 1)),  dω = A(x0,y0) − A(x0,y1) − A(x1,y0) + A(x1,y1).
double CubeTexelSolidAngle(int size, int i, int j);
double CubeAreaElement(double x, double y);  // A(x, y) above

// dω per unit pixel area at pixel coordinates (x, y) of a face of `size`: (2/N)² / (1+sc²+tc²)^1.5.
// Inline: the fast resampler weighs every tap by it (out of line it was 7% of a conversion).
inline double CubeJacobian(int size, double x, double y) {
  const double sc = 2.0 * x / size - 1.0, tc = 2.0 * y / size - 1.0;
  const double r2 = 1.0 + sc * sc + tc * tc;
  const double texel = 2.0 / size;
  return texel * texel / (r2 * std::sqrt(r2));
}

const char* CubeFaceName(CubeFace face);  // "px", "nx", "py", "ny", "pz", "nz"

}  // namespace probebake
