#include "probebake/sphere/sampler_detail.h"

#include <algorithm>
#include <string>

#include "probebake/core/error.h"
#include "probebake/sphere/cube.h"
#include "probebake/sphere/disc.h"

namespace probebake {

EnvSampler::EnvSampler(const EnvMap& map) : map_(map), width_(map.Width()), height_(map.Height()) {
  // The border filling and the lookups index every face by the first face's size, and a cube's
  // borders by its side: anything else would read past the faces.
  const int expected = Traits(map.layout).faces;
  PROBEBAKE_CHECK(map.FaceCount() == expected && width_ >= 1 && height_ >= 1, std::string("a ") + LayoutName(map.layout) + " map needs " +
                                                                                  std::to_string(expected) + " non-empty face(s), this one has " +
                                                                                  std::to_string(map.FaceCount()));
  for (const Image& face : map.faces)
    PROBEBAKE_CHECK(face.Width() == width_ && face.Height() == height_ && (map.layout != Layout::Cube || width_ == height_),
                    std::string("a ") + LayoutName(map.layout) + " map's faces must be of one size" +
                        (map.layout == Layout::Cube ? " and square" : "") + ", this one has " + std::to_string(face.Width()) + "x" +
                        std::to_string(face.Height()) + " beside " + std::to_string(width_) + "x" + std::to_string(height_));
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

Rgba EnvSampler::BilinearNotCube(const Vec3& d) const {
  // The disc and octahedral lookups need a unit vector.
  return Bilinear(DirectionToTexelPoint(map_.layout, width_, height_, IsScaleFreeLookup(map_.layout) ? d : glm::normalize(d)));
}

}  // namespace probebake
