#pragma once
// Bilinear lookup of an environment map by direction, continuous across every place where a
// layout's image edge is not an edge of the sphere: cube edges and corners, the lat-long seam and
// both poles, the octahedral fold, the disc rim. Each face is copied once into an image with a
// one-texel border holding the texels that lie across that edge on the sphere, so the lookup
// itself is a plain 2×2 bilinear tap. The border is kept apart from the texels (a ring of
// 2(W+2) + 2H per face), so the map is not copied: on these VMs a fresh 8 MiB costs more to fault
// in than the lookups it would save.
//   - lat-long: columns wrap; the row above the top is row 0 turned by half a turn (the texel at
//     θ = −δ, φ is the texel at θ = +δ, φ + π), likewise below the bottom.
//   - cube: a border texel is the neighbour face's texel nearest to its (extrapolated) direction;
//     a corner border texel is the mean of the three texels that meet at that cube corner, so
//     all three faces agree at the corner point.
//   - octahedral: the border mirrors about the middle of each edge (p and its reflection across
//     an edge midpoint decode to the same direction); corners take the opposite corner.
//   - disc layouts: texels beyond the rim (not part of the map) take the nearest texel inside it;
//     these maps are copied, since texels inside the image change.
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
  // Texel (x, y) of a face for x in [−1, W] and y in [−1, H]: a texel of the map inside, the
  // border outside.
  const float* Tap(int face, int x, int y) const {
    if (x >= 0 && y >= 0 && x < width_ && y < height_) return texels_[face] + (size_t(y) * width_ + x) * 4;
    return BorderTexel(face, x, y);
  }
  const float* BorderTexel(int face, int x, int y) const { return &border_[face][BorderIndex(x, y) * 4]; }
  float* BorderTexel(int face, int x, int y) { return &border_[face][BorderIndex(x, y) * 4]; }
  size_t BorderIndex(int x, int y) const {
    if (y < 0) return size_t(x + 1);                                        // the row above
    if (y >= height_) return size_t(width_ + 2) + size_t(x + 1);            // the row below
    return 2 * size_t(width_ + 2) + (x < 0 ? 0 : size_t(height_)) + size_t(y);  // left, right
  }
  void FillBorder(int face);
  void FillDiscBeyondRim(Image& face);

  const EnvMap& map_;
  int width_, height_;
  std::vector<const float*> texels_;  // per face: the map's, or ownedFaces_' for disc layouts
  std::vector<Image> ownedFaces_;
  std::vector<std::vector<float>> border_;
};

}  // namespace probebake
