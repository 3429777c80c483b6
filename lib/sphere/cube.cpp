#include "probebake/sphere/cube.h"

namespace probebake {

Vec3 CubeToDirection(CubeFace face, double s, double t) {
  const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
  switch (face) {
    case CubeFace::PosX: return {1.0, -tc, -sc};
    case CubeFace::NegX: return {-1.0, -tc, sc};
    case CubeFace::PosY: return {sc, 1.0, tc};
    case CubeFace::NegY: return {sc, -1.0, -tc};
    case CubeFace::PosZ: return {sc, -tc, 1.0};
    case CubeFace::NegZ: return {-sc, -tc, -1.0};
  }
  return {1.0, 0.0, 0.0};
}

double CubeAreaElement(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }

double CubeTexelSolidAngle(int size, int i, int j) {
  const double x0 = 2.0 * i / size - 1.0, x1 = 2.0 * (i + 1) / size - 1.0;
  const double y0 = 2.0 * j / size - 1.0, y1 = 2.0 * (j + 1) / size - 1.0;
  return CubeAreaElement(x0, y0) - CubeAreaElement(x0, y1) - CubeAreaElement(x1, y0) + CubeAreaElement(x1, y1);
}

const char* CubeFaceName(CubeFace face) {
  static const char* kNames[] = {"px", "nx", "py", "ny", "pz", "nz"};
  return kNames[int(face)];
}

}  // namespace probebake
