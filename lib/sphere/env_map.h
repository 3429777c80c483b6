#pragma once
// An environment map in one of the sphere layouts, and the layout-generic operations every
// algorithm uses: texel → direction, direction → texel, exact texel solid angle, point Jacobian.
// Pixel coordinates are continuous (TexelPoint, sphere/layout.h); each operation reads the
// layout's row of the traits table.
#include <string>
#include <vector>

#include "probebake/core/math.h"
#include "probebake/image/image.h"
#include "probebake/sphere/layout.h"

namespace probebake {

struct EnvMap {
  Layout layout = Layout::LatLong;
  std::vector<Image> faces;  // six (index order +X −X +Y −Y +Z −Z) for a cube, else one

  int Width() const { return faces.empty() ? 0 : faces[0].Width(); }
  int Height() const { return faces.empty() ? 0 : faces[0].Height(); }
  int FaceCount() const { return int(faces.size()); }
};

Vec3 TexelPointToDirection(Layout layout, int width, int height, const TexelPoint& p);  // normalised
// The same direction, not normalised for the cube (the point on the face): for consumers that are
// scale-free, such as DirectionToTexelPoint into a lat-long or cube map. The normalisation is
// most of the cost of a cube texel's direction.
Vec3 TexelPointToRay(Layout layout, int width, int height, const TexelPoint& p);
TexelPoint DirectionToTexelPoint(Layout layout, int width, int height, const Vec3& d);
// Exact solid angle of texel (i, j) of `face`; over the whole map the texels sum to 4π.
double TexelSolidAngle(Layout layout, int width, int height, int face, int i, int j);
// dω per unit pixel area at p.
double TexelJacobian(Layout layout, int width, int height, const TexelPoint& p);
// False for disc texels whose centre lies outside the disc (not part of the map).
bool TexelInDomain(Layout layout, int width, int height, int i, int j);

// Allocates a map of the layout with every texel zero (alpha 1).
EnvMap MakeEnvMap(Layout layout, int width, int height);

// The exact solid angle of every texel of one map shape, computed once.
class SolidAngleTable {
 public:
  SolidAngleTable(Layout layout, int width, int height);
  double At(int face, int i, int j) const;

 private:
  Layout layout_;
  int width_, height_;
  std::vector<double> values_;  // per row for lat-long, per texel of one face otherwise
};

}  // namespace probebake
