#include "sphere/sampler.h"

#include <algorithm>

#include "sphere/cube.h"
#include "sphere/disc.h"

namespace probebake {

EnvSampler::EnvSampler(const EnvMap& map) : map_(map), width_(map.Width()), height_(map.Height()) {
  if (IsDiscLayout(map.layout)) {
    ownedFaces_ = map.faces;
    for (Image& face : ownedFaces_) FillDiscBeyondRim(face);
    for (const Image& face : ownedFaces_) texels_.push_back(face.Data());
  } else {
    for (const Image& face : map.faces) texels_.push_back(face.Data());
  }
  border_.assign(map.FaceCount(), std::vector<float>((2 * size_t(width_ + 2) + 2 * size_t(height_)) * 4, 0.0f));
  for (int f = 0; f < map.FaceCount(); ++f) FillBorder(f);
}

void EnvSampler::FillDiscBeyondRim(Image& face) {
  // Texels beyond the rim take the texel just inside the rim along the same radius.
  const int w = width_, h = height_;
  const double inner = 1.0 - 0.75 * 2.0 / std::min(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (DiscTexelInside(w, h, x, y)) continue;
      Vec2 ab = PixelToDisc(w, h, x + 0.5, y + 0.5);
      ab *= inner / glm::length(ab);
      const Vec2 px = DiscToPixel(w, h, ab);
      const int sx = std::clamp(int(std::floor(px.x)), 0, w - 1);
      const int sy = std::clamp(int(std::floor(px.y)), 0, h - 1);
      std::copy_n(face.Texel(sx, sy), 4, face.Texel(x, y));
    }
}

void EnvSampler::FillBorder(int face) {
  const int w = width_, h = height_;
  auto copy = [&](int x, int y, const float* src) { std::copy_n(src, 4, BorderTexel(face, x, y)); };
  auto at = [&](int x, int y) { return Tap(face, x, y); };
  switch (map_.layout) {
    case Layout::LatLong: {
      for (int y = 0; y < h; ++y) {
        copy(-1, y, at(w - 1, y));
        copy(w, y, at(0, y));
      }
      for (int x = -1; x <= w; ++x) {
        const int across = ((x + w / 2) % w + w) % w;
        copy(x, -1, at(across, 0));
        copy(x, h, at(across, h - 1));
      }
      return;
    }
    case Layout::Octahedral: {
      for (int k = 0; k < w; ++k) {
        copy(-1, k, at(0, h - 1 - k));
        copy(w, k, at(w - 1, h - 1 - k));
        copy(k, -1, at(w - 1 - k, 0));
        copy(k, h, at(w - 1 - k, h - 1));
      }
      copy(-1, -1, at(w - 1, h - 1));
      copy(w, -1, at(0, h - 1));
      copy(-1, h, at(w - 1, 0));
      copy(w, h, at(0, 0));
      return;
    }
    case Layout::MirrorBall:
    case Layout::Angular: {
      // Beyond the image edge is beyond the rim too: the nearest edge texel (already rim-filled).
      for (int x = -1; x <= w; ++x) {
        copy(x, -1, at(std::clamp(x, 0, w - 1), 0));
        copy(x, h, at(std::clamp(x, 0, w - 1), h - 1));
      }
      for (int y = 0; y < h; ++y) {
        copy(-1, y, at(0, y));
        copy(w, y, at(w - 1, y));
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
          const float* a = at(ix, iy);
          const float* b = at(cx, iy);
          const float* c = at(ix, cy);
          float* out = BorderTexel(face, cx, cy);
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
  float out[4];
  for (int c = 0; c < 4; ++c) {
    const float top = t00[c] + fx * (t10[c] - t00[c]);
    const float bottom = t01[c] + fx * (t11[c] - t01[c]);
    out[c] = top + fy * (bottom - top);
  }
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace probebake
