#include "sphere/sampler.h"

#include <algorithm>

#include "sphere/cube.h"
#include "sphere/disc.h"

namespace probebake {

EnvSampler::EnvSampler(const EnvMap& map) : map_(map), width_(map.Width()), height_(map.Height()) {
  padded_.resize(map.FaceCount());
  for (int f = 0; f < map.FaceCount(); ++f) {
    padded_[f].assign(size_t(width_ + 2) * (height_ + 2) * 4, 0.0f);
    for (int y = 0; y < height_; ++y)
      std::copy_n(map.faces[f].Texel(0, y), size_t(width_) * 4, Padded(f, 0, y));
  }
  for (int f = 0; f < map.FaceCount(); ++f) FillBorder(f);
}

void EnvSampler::FillBorder(int face) {
  const int w = width_, h = height_;
  auto copy = [&](int x, int y, const float* src) { std::copy_n(src, 4, Padded(face, x, y)); };
  switch (map_.layout) {
    case Layout::LatLong: {
      for (int y = 0; y < h; ++y) {
        copy(-1, y, Padded(face, w - 1, y));
        copy(w, y, Padded(face, 0, y));
      }
      for (int x = -1; x <= w; ++x) {
        const int across = ((x + w / 2) % w + w) % w;
        copy(x, -1, Padded(face, across, 0));
        copy(x, h, Padded(face, across, h - 1));
      }
      return;
    }
    case Layout::Octahedral: {
      for (int k = 0; k < w; ++k) {
        copy(-1, k, Padded(face, 0, h - 1 - k));
        copy(w, k, Padded(face, w - 1, h - 1 - k));
        copy(k, -1, Padded(face, w - 1 - k, 0));
        copy(k, h, Padded(face, w - 1 - k, h - 1));
      }
      copy(-1, -1, Padded(face, w - 1, h - 1));
      copy(w, -1, Padded(face, 0, h - 1));
      copy(-1, h, Padded(face, w - 1, 0));
      copy(w, h, Padded(face, 0, 0));
      return;
    }
    case Layout::MirrorBall:
    case Layout::Angular: {
      // Texels beyond the rim take the texel just inside the rim along the same radius.
      for (int y = -1; y <= h; ++y)
        for (int x = -1; x <= w; ++x) {
          const bool outside = x < 0 || y < 0 || x >= w || y >= h || !DiscTexelInside(w, h, x, y);
          if (!outside) continue;
          Vec2 ab = PixelToDisc(w, h, x + 0.5, y + 0.5);
          const double r = glm::length(ab);
          const double inner = 1.0 - 0.75 * 2.0 / std::min(w, h);  // just inside the rim
          ab *= r > 0 ? inner / r : 0.0;
          const Vec2 px = DiscToPixel(w, h, ab);
          const int sx = std::clamp(int(std::floor(px.x)), 0, w - 1);
          const int sy = std::clamp(int(std::floor(px.y)), 0, h - 1);
          copy(x, y, Padded(face, sx, sy));
        }
      return;
    }
    case Layout::Cube: {
      const int n = w;
      auto neighbour = [&](int x, int y) {
        const Vec3 d = CubeToDirection(CubeFace(face), (x + 0.5) / n, (y + 0.5) / n);
        const CubeAddress a = DirectionToCube(d);
        const int sx = std::clamp(int(std::floor(a.s * n)), 0, n - 1);
        const int sy = std::clamp(int(std::floor(a.t * n)), 0, n - 1);
        return map_.faces[int(a.face)].Texel(sx, sy);
      };
      for (int k = 0; k < n; ++k) {
        copy(-1, k, neighbour(-1, k));
        copy(n, k, neighbour(n, k));
        copy(k, -1, neighbour(k, -1));
        copy(k, n, neighbour(k, n));
      }
      for (int cy : {-1, n})
        for (int cx : {-1, n}) {
          const int ix = cx < 0 ? 0 : n - 1, iy = cy < 0 ? 0 : n - 1;  // the face's own corner texel
          const float* a = Padded(face, ix, iy);
          const float* b = Padded(face, cx, iy);
          const float* c = Padded(face, ix, cy);
          float* out = Padded(face, cx, cy);
          for (int ch = 0; ch < 4; ++ch) out[ch] = (a[ch] + b[ch] + c[ch]) / 3.0f;
        }
      return;
    }
  }
}

Rgba EnvSampler::Bilinear(const Vec3& d) const {
  // Lat-long and cube lookups are scale-free; the disc and octahedral ones need a unit vector.
  const bool scaleFree = map_.layout == Layout::LatLong || map_.layout == Layout::Cube;
  return Bilinear(DirectionToTexelPoint(map_.layout, width_, height_, scaleFree ? d : glm::normalize(d)));
}

Rgba EnvSampler::Bilinear(const TexelPoint& p) const {
  const double px = std::clamp(p.x - 0.5, -1.0, double(width_));
  const double py = std::clamp(p.y - 0.5, -1.0, double(height_));
  int x0 = int(std::floor(px)), y0 = int(std::floor(py));
  x0 = std::min(x0, width_ - 1);
  y0 = std::min(y0, height_ - 1);
  const float fx = float(px - x0), fy = float(py - y0);
  const float* t00 = Padded(p.face, x0, y0);
  const float* t10 = Padded(p.face, x0 + 1, y0);
  const float* t01 = Padded(p.face, x0, y0 + 1);
  const float* t11 = Padded(p.face, x0 + 1, y0 + 1);
  float out[4];
  for (int c = 0; c < 4; ++c) {
    const float top = t00[c] + fx * (t10[c] - t00[c]);
    const float bottom = t01[c] + fx * (t11[c] - t01[c]);
    out[c] = top + fy * (bottom - top);
  }
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace probebake
