#pragma once
// Bilinear lookup of an environment map by direction, continuous across every place where a
// layout's image edge is not an edge of the sphere: cube edges and corners, the lat-long seam and
// both poles, the octahedral fold, the disc rim. Each face is copied once into an image with a
// one-texel border holding the texels that lie across that edge on the sphere, so the lookup
// itself is a plain 2×2 bilinear tap with no special cases.
//   - lat-long: columns wrap; the row above the top is row 0 turned by half a turn (the texel at
//     θ = −δ, φ is the texel at θ = +δ, φ + π), likewise below the bottom.
//   - cube: a border texel is the neighbour face's texel nearest to its (extrapolated) direction;
//     a corner border texel is the mean of the three texels that meet at that cube corner, so
//     all three faces agree at the corner point.
//   - octahedral: the border mirrors about the middle of each edge (p and its reflection across
//     an edge midpoint decode to the same direction); corners take the opposite corner.
//   - disc layouts: texels beyond the rim (not part of the map) take the nearest texel inside it.
#include <vector>

#include "sphere/env_map.h"

namespace probebake {

class EnvSampler {
 public:
  explicit EnvSampler(const EnvMap& map);

  // `d` need not be normalised.
  Rgba Bilinear(const Vec3& d) const;
  Rgba Bilinear(const TexelPoint& p) const;  // in the map's own pixel coordinates
  const EnvMap& Map() const { return map_; }

 private:
  const float* Padded(int face, int x, int y) const {  // x, y in [−1, size]
    return &padded_[face][(size_t(y + 1) * (width_ + 2) + (x + 1)) * 4];
  }
  float* Padded(int face, int x, int y) { return &padded_[face][(size_t(y + 1) * (width_ + 2) + (x + 1)) * 4]; }
  void FillBorder(int face);

  const EnvMap& map_;
  int width_, height_;
  std::vector<std::vector<float, LargeBufferAllocator<float>>> padded_;
};

}  // namespace probebake
