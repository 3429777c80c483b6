#include "sphere/env_map.h"

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "sphere/angular.h"
#include "sphere/cube.h"
#include "sphere/disc.h"
#include "sphere/latlong.h"
#include "sphere/mirror_ball.h"
#include "sphere/octahedral.h"

namespace probebake {

const char* LayoutName(Layout layout) {
  switch (layout) {
    case Layout::LatLong: return "latlong";
    case Layout::MirrorBall: return "mirrorball";
    case Layout::Angular: return "angular";
    case Layout::Octahedral: return "octahedral";
    case Layout::Cube: return "cube";
  }
  return "?";
}

std::optional<Layout> ParseLayout(const std::string& name) {
  for (Layout l : {Layout::LatLong, Layout::MirrorBall, Layout::Angular, Layout::Octahedral, Layout::Cube})
    if (name == LayoutName(l)) return l;
  if (name == "equirect" || name == "equirectangular") return Layout::LatLong;
  return std::nullopt;
}

bool IsDiscLayout(Layout layout) { return layout == Layout::MirrorBall || layout == Layout::Angular; }

Vec3 TexelPointToDirection(Layout layout, int width, int height, const TexelPoint& p) {
  const Vec3 ray = TexelPointToRay(layout, width, height, p);
  return layout == Layout::Cube ? glm::normalize(ray) : ray;
}

Vec3 TexelPointToRay(Layout layout, int width, int height, const TexelPoint& p) {
  switch (layout) {
    case Layout::LatLong: return LatLongToDirection({p.x / width, p.y / height});
    case Layout::MirrorBall: return MirrorBallToDirection(PixelToDisc(width, height, p.x, p.y));
    case Layout::Angular: return AngularToDirection(PixelToDisc(width, height, p.x, p.y));
    case Layout::Octahedral: return OctahedralToDirection({p.x / width, p.y / height});
    case Layout::Cube: return CubeToDirection(CubeFace(p.face), p.x / width, p.y / height);
  }
  return {0, 0, 1};
}

TexelPoint DirectionToTexelPoint(Layout layout, int width, int height, const Vec3& d) {
  switch (layout) {
    case Layout::LatLong: {
      const Vec2 uv = DirectionToLatLong(d);
      return {0, uv.x * width, uv.y * height};
    }
    case Layout::MirrorBall: {
      const Vec2 px = DiscToPixel(width, height, DirectionToMirrorBall(d));
      return {0, px.x, px.y};
    }
    case Layout::Angular: {
      const Vec2 px = DiscToPixel(width, height, DirectionToAngular(d));
      return {0, px.x, px.y};
    }
    case Layout::Octahedral: {
      const Vec2 uv = DirectionToOctahedral(d);
      return {0, uv.x * width, uv.y * height};
    }
    case Layout::Cube: {
      const CubeAddress a = DirectionToCube(d);
      return {int(a.face), a.s * width, a.t * height};
    }
  }
  return {};
}

double TexelSolidAngle(Layout layout, int width, int height, int face, int i, int j) {
  (void)face;  // every face of a cube has the same texel solid angles
  switch (layout) {
    case Layout::LatLong: return LatLongTexelSolidAngle(width, height, j);
    case Layout::MirrorBall: return MirrorBallTexelSolidAngle(width, height, i, j);
    case Layout::Angular: return AngularTexelSolidAngle(width, height, i, j);
    case Layout::Octahedral: return OctahedralTexelSolidAngle(width, i, j);
    case Layout::Cube: return CubeTexelSolidAngle(width, i, j);
  }
  return 0.0;
}

double TexelJacobian(Layout layout, int width, int height, const TexelPoint& p) {
  switch (layout) {
    case Layout::LatLong: return LatLongJacobian(width, height, p.y);
    case Layout::MirrorBall: return MirrorBallJacobian(width, height, p.x, p.y);
    case Layout::Angular: return AngularJacobian(width, height, p.x, p.y);
    case Layout::Octahedral: return OctahedralJacobian(width, p.x, p.y);
    case Layout::Cube: return CubeJacobian(width, p.x, p.y);
  }
  return 0.0;
}

bool TexelInDomain(Layout layout, int width, int height, int i, int j) {
  return !IsDiscLayout(layout) || DiscTexelInside(width, height, i, j);
}

EnvMap MakeEnvMap(Layout layout, int width, int height) {
  PROBEBAKE_CHECK(width > 0 && height > 0, "map size must be positive");
  if (layout != Layout::LatLong)
    PROBEBAKE_CHECK(width == height, std::string(LayoutName(layout)) + " maps must be square");
  EnvMap map;
  map.layout = layout;
  // One by one: assign(n, Image(…)) would zero a prototype and copy it into n fresh buffers.
  for (int f = 0; f < (layout == Layout::Cube ? 6 : 1); ++f) map.faces.emplace_back(width, height);
  return map;
}

SolidAngleTable::SolidAngleTable(Layout layout, int width, int height)
    : layout_(layout), width_(width), height_(height) {
  if (layout == Layout::LatLong) {
    values_.resize(height);
    for (int j = 0; j < height; ++j) values_[j] = LatLongTexelSolidAngle(width, height, j);
    return;
  }
  values_.resize(size_t(width) * height);
  auto at = [&](int i, int j) -> double& { return values_[size_t(j) * width + i]; };
  // Every square layout's texel solid angles are symmetric under i → W−1−i and j → H−1−j (the
  // maps depend on |x| and |y| only), so one quadrant is computed and mirrored.
  const int qw = (width + 1) / 2, qh = (height + 1) / 2;
  if (layout == Layout::Cube) {
    // The cube formula is a difference of A(x, y) at the texel's corners: evaluate each corner once.
    std::vector<double> corner(size_t(qw + 1) * (qh + 1));
    for (int j = 0; j <= qh; ++j)
      for (int i = 0; i <= qw; ++i)
        corner[size_t(j) * (qw + 1) + i] = CubeAreaElement(2.0 * i / width - 1.0, 2.0 * j / height - 1.0);
    auto a = [&](int i, int j) { return corner[size_t(j) * (qw + 1) + i]; };
    for (int j = 0; j < qh; ++j)
      for (int i = 0; i < qw; ++i) at(i, j) = a(i, j) - a(i, j + 1) - a(i + 1, j) + a(i + 1, j + 1);
  } else {
    tbb::parallel_for(0, qh, [&](int j) {
      for (int i = 0; i < qw; ++i) at(i, j) = TexelSolidAngle(layout, width, height, 0, i, j);
    });
  }
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      if (i >= qw || j >= qh) at(i, j) = at(std::min(i, width - 1 - i), std::min(j, height - 1 - j));
}

double SolidAngleTable::At(int face, int i, int j) const {
  (void)face;
  if (layout_ == Layout::LatLong) return values_[j];
  return values_[size_t(j) * width_ + i];
}

}  // namespace probebake
