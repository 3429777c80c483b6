#pragma once
// Private to lib/ (not installed): its interface is SSE (__m128), inline for the resampler and
// the prefilter, which call it per tap.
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
#include <xmmintrin.h>

#include <algorithm>
#include <vector>

#include "probebake/sphere/cube.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

class EnvSampler {
 public:
  explicit EnvSampler(const EnvMap& map);

  // `d` need not be normalised.
  Rgba Bilinear(const Vec3& d) const;  // inline for cubes (the prefilter's every tap)
  // A cube map's lookup at an address already found (one direction read from several mips).
  Rgba Bilinear(const CubeAddress& a) const { return Bilinear(TexelPoint{int(a.face), a.s * width_, a.t * height_}); }
  Rgba Bilinear(const TexelPoint& p) const;        // in the map's own pixel coordinates
  __m128 BilinearRgba(const TexelPoint& p) const;  // the same, as four packed floats (R, G, B, A)
  // The same where the caller knows 0.5 ≤ x < W − 0.5 and 0.5 ≤ y < H − 0.5: four texels of the
  // face itself, no clamping and no border.
  __m128 BilinearRgbaInterior(int face, double x, double y) const;
  // BilinearRgba with the interior's lookup inline, for per-tap loops (GCC leaves BilinearRgba
  // out of line there): the same bits, the border only within half a texel of a face's edge.
  __m128 BilinearRgbaInlined(const TexelPoint& p) const {
    return p.x >= 0.5 && p.x < width_ - 0.5 && p.y >= 0.5 && p.y < height_ - 0.5 ? BilinearRgbaInterior(p.face, p.x, p.y) : BilinearRgba(p);
  }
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
    const int column = x + 1;                                                   // x ≥ −1
    if (y < 0) return size_t(column);                                           // the row above
    if (y >= height_) return size_t(width_ + 2) + size_t(column);               // the row below
    return 2 * size_t(width_ + 2) + (x < 0 ? 0 : size_t(height_)) + size_t(y);  // left, right
  }
  Rgba BilinearNotCube(const Vec3& d) const;
  // The bilinear blend of four RGBA texels, the four channels at once (SSE is part of the
  // x86-64 baseline).
  static __m128 Lerp2x2(const float* t00, const float* t10, const float* t01, const float* t11, float fx, float fy) {
    const __m128 a = _mm_loadu_ps(t00), b = _mm_loadu_ps(t10), c = _mm_loadu_ps(t01), d = _mm_loadu_ps(t11);
    const __m128 vx = _mm_set1_ps(fx), vy = _mm_set1_ps(fy);
    const __m128 top = _mm_add_ps(a, _mm_mul_ps(vx, _mm_sub_ps(b, a)));
    const __m128 bottom = _mm_add_ps(c, _mm_mul_ps(vx, _mm_sub_ps(d, c)));
    return _mm_add_ps(top, _mm_mul_ps(vy, _mm_sub_ps(bottom, top)));
  }
  void FillBorder(int face);
  void FillDiscBeyondRim(Image& face);

  const EnvMap& map_;
  int width_, height_;
  std::vector<const float*> texels_;  // per face: the map's, or ownedFaces_' for disc layouts
  std::vector<Image> ownedFaces_;
  std::vector<std::vector<float>> border_;
};

// Inline: the resampler calls it for every node (out of line it cost a fifth of a conversion).
inline __m128 EnvSampler::BilinearRgba(const TexelPoint& p) const {
  const double px = std::clamp(p.x - 0.5, -1.0, double(width_));
  const double py = std::clamp(p.y - 0.5, -1.0, double(height_));
  // floor by truncation of a non-negative number: px, py ≥ −1 here, and std::floor is a library
  // call on the x86-64 baseline (no SSE4.1), which this per-node path cannot afford.
  int x0 = int(px + 1.0) - 1, y0 = int(py + 1.0) - 1;
  x0 = std::min(x0, width_ - 1);
  y0 = std::min(y0, height_ - 1);
  const float fx = float(px - x0), fy = float(py - y0);
  const float *t00, *t10, *t01, *t11;
  if (x0 >= 0 && y0 >= 0 && x0 + 1 < width_ && y0 + 1 < height_) {  // the common case: no border
    t00 = texels_[p.face] + (size_t(y0) * width_ + x0) * 4;
    t10 = t00 + 4;
    t01 = t00 + size_t(width_) * 4;
    t11 = t01 + 4;
  } else {
    t00 = Tap(p.face, x0, y0);
    t10 = Tap(p.face, x0 + 1, y0);
    t01 = Tap(p.face, x0, y0 + 1);
    t11 = Tap(p.face, x0 + 1, y0 + 1);
  }
  return Lerp2x2(t00, t10, t01, t11, fx, fy);
}

inline __m128 EnvSampler::BilinearRgbaInterior(int face, double x, double y) const {
  const double px = x - 0.5, py = y - 0.5;  // ≥ 0: truncation is floor
  const int x0 = int(px), y0 = int(py);
  const float fx = float(px - x0), fy = float(py - y0);
  const float* t00 = texels_[face] + (size_t(y0) * width_ + x0) * 4;
  const float* t01 = t00 + size_t(width_) * 4;
  return Lerp2x2(t00, t00 + 4, t01, t01 + 4, fx, fy);
}

inline Rgba EnvSampler::Bilinear(const TexelPoint& p) const {
  alignas(16) float out[4];
  _mm_store_ps(out, BilinearRgba(p));
  return {out[0], out[1], out[2], out[3]};
}

inline Rgba EnvSampler::Bilinear(const Vec3& d) const {
  if (map_.layout != Layout::Cube) return BilinearNotCube(d);
  return Bilinear(DirectionToCube(d));  // what DirectionToTexelPoint does for a cube
}

}  // namespace probebake
