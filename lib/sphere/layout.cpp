#include "probebake/sphere/layout.h"

#include "probebake/sphere/angular.h"
#include "probebake/sphere/cube.h"
#include "probebake/sphere/disc.h"
#include "probebake/sphere/latlong.h"
#include "probebake/sphere/mirror_ball.h"
#include "probebake/sphere/octahedral.h"

namespace probebake {
// One row per layout, in enum order; the mappings are the formulas of each layout's own file.
// Columns: layout, name, aliases, faces, aspect, square, disc, wrapsAround, straightEdges,
// rowSolidAngle, scaleFreeLookup, unitRays, toRay, toTexel, texelSolidAngle, jacobian, discPotential.
// One row per line group reads better than what ColumnLimit 0 makes of the lambdas:
// clang-format off
constexpr LayoutTraits kLayoutTraits[] = {
    {Layout::LatLong, "latlong", {"equirect", "equirectangular"}, 1, 2, false, false, true, false, true, true, true,
     [](int w, int h, const TexelPoint& p) { return LatLongToDirection({p.x / w, p.y / h}); },
     [](int w, int h, const Vec3& d) {
       const Vec2 uv = DirectionToLatLong(d);
       return TexelPoint{0, uv.x * w, uv.y * h};
     },
     [](int w, int h, int, int j) { return LatLongTexelSolidAngle(w, h, j); },
     [](int w, int h, const TexelPoint& p) { return LatLongJacobian(w, h, p.y); },
     nullptr},
    {Layout::MirrorBall, "mirrorball", {nullptr, nullptr}, 1, 1, true, true, false, false, false, false, true,
     [](int w, int h, const TexelPoint& p) { return MirrorBallToDirection(PixelToDisc(w, h, p.x, p.y)); },
     [](int w, int h, const Vec3& d) {
       const Vec2 px = DiscToPixel(w, h, DirectionToMirrorBall(d));
       return TexelPoint{0, px.x, px.y};
     },
     [](int w, int h, int i, int j) { return MirrorBallTexelSolidAngle(w, h, i, j); },
     [](int w, int h, const TexelPoint& p) { return MirrorBallJacobian(w, h, p.x, p.y); },
     MirrorBallPotential},
    {Layout::Angular, "angular", {nullptr, nullptr}, 1, 1, true, true, false, false, false, false, true,
     [](int w, int h, const TexelPoint& p) { return AngularToDirection(PixelToDisc(w, h, p.x, p.y)); },
     [](int w, int h, const Vec3& d) {
       const Vec2 px = DiscToPixel(w, h, DirectionToAngular(d));
       return TexelPoint{0, px.x, px.y};
     },
     [](int w, int h, int i, int j) { return AngularTexelSolidAngle(w, h, i, j); },
     [](int w, int h, const TexelPoint& p) { return AngularJacobian(w, h, p.x, p.y); },
     AngularPotential},
    {Layout::Octahedral, "octahedral", {nullptr, nullptr}, 1, 1, true, false, false, true, false, false, true,
     [](int w, int h, const TexelPoint& p) { return OctahedralToDirection({p.x / w, p.y / h}); },
     [](int w, int h, const Vec3& d) {
       const Vec2 uv = DirectionToOctahedral(d);
       return TexelPoint{0, uv.x * w, uv.y * h};
     },
     [](int w, int, int i, int j) { return OctahedralTexelSolidAngle(w, i, j); },
     [](int w, int, const TexelPoint& p) { return OctahedralJacobian(w, p.x, p.y); },
     nullptr},
    {Layout::Cube, "cube", {nullptr, nullptr}, kCubeFaceCount, 1, true, false, false, true, false, true, false,
     [](int w, int h, const TexelPoint& p) { return CubeToDirection(CubeFace(p.face), p.x / w, p.y / h); },
     [](int w, int h, const Vec3& d) {
       const CubeAddress a = DirectionToCube(d);
       return TexelPoint{int(a.face), a.s * w, a.t * h};
     },
     [](int w, int, int i, int j) { return CubeTexelSolidAngle(w, i, j); },
     [](int w, int, const TexelPoint& p) { return CubeJacobian(w, p.x, p.y); },
     nullptr},
};
// clang-format on
constexpr int kLayoutCount = int(sizeof kLayoutTraits / sizeof kLayoutTraits[0]);

namespace {
constexpr bool RowsInEnumOrder() {
  for (int k = 0; k < kLayoutCount; ++k)
    if (int(kLayoutTraits[k].layout) != k) return false;
  return true;
}
static_assert(RowsInEnumOrder(), "kLayoutTraits must list the layouts in enum order: Traits() indexes it");
}  // namespace

std::optional<Layout> ParseLayout(const std::string& name) {
  for (const LayoutTraits& t : kLayoutTraits) {
    if (name == t.name) return t.layout;
    for (const char* alias : t.aliases)
      if (alias && name == alias) return t.layout;
  }
  return std::nullopt;
}

}  // namespace probebake
