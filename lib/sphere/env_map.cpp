#include "probebake/sphere/env_map.h"

#include <tbb/parallel_for.h>

#include "probebake/core/error.h"
#include "probebake/sphere/cube.h"
#include "probebake/sphere/disc.h"

namespace probebake {

Vec3 TexelPointToDirection(Layout layout, int width, int height, const TexelPoint& p) {
  const Vec3 ray = Traits(layout).toRay(width, height, p);
  return Traits(layout).unitRays ? ray : glm::normalize(ray);
}

Vec3 TexelPointToRay(Layout layout, int width, int height, const TexelPoint& p) { return Traits(layout).toRay(width, height, p); }

TexelPoint DirectionToTexelPoint(Layout layout, int width, int height, const Vec3& d) { return Traits(layout).toTexel(width, height, d); }

double TexelSolidAngle(Layout layout, int width, int height, int face, int i, int j) {
  (void)face;  // every face of a cube has the same texel solid angles
  return Traits(layout).texelSolidAngle(width, height, i, j);
}

double TexelJacobian(Layout layout, int width, int height, const TexelPoint& p) { return Traits(layout).jacobian(width, height, p); }

bool TexelInDomain(Layout layout, int width, int height, int i, int j) { return !Traits(layout).disc || DiscTexelInside(width, height, i, j); }

EnvMap MakeEnvMap(Layout layout, int width, int height) {
  PROBEBAKE_CHECK(width > 0 && height > 0, "map size must be positive");
  const LayoutTraits& traits = Traits(layout);
  if (traits.square) PROBEBAKE_CHECK(width == height, std::string(traits.name) + " maps must be square");
  EnvMap map;
  map.layout = layout;
  // One by one: assign(n, Image(…)) would zero a prototype and copy it into n fresh buffers.
  for (int f = 0; f < traits.faces; ++f) map.faces.emplace_back(width, height);
  return map;
}

SolidAngleTable::SolidAngleTable(Layout layout, int width, int height) : layout_(layout), width_(width), height_(height) {
  if (Traits(layout).rowSolidAngle) {
    values_.resize(height);
    for (int j = 0; j < height; ++j) values_[j] = TexelSolidAngle(layout, width, height, 0, 0, j);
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
      for (int i = 0; i <= qw; ++i) corner[size_t(j) * (qw + 1) + i] = CubeAreaElement(2.0 * i / width - 1.0, 2.0 * j / height - 1.0);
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
  if (Traits(layout_).rowSolidAngle) return values_[j];
  return values_[size_t(j) * width_ + i];
}

}  // namespace probebake
