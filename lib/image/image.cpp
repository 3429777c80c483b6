#include "probebake/image/image.h"

#include <algorithm>

namespace probebake {

Image::Image(int width, int height) : width_(width), height_(height) {
  data_.assign(size_t(width) * size_t(height) * 4, 0.0f);
  for (size_t i = 3; i < data_.size(); i += 4) data_[i] = 1.0f;
}

Image Image::Crop(int x0, int y0, int w, int h, bool rotate180) const {
  Image out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = rotate180 ? x0 + w - 1 - x : x0 + x;
      const int sy = rotate180 ? y0 + h - 1 - y : y0 + y;
      std::copy_n(Texel(sx, sy), 4, out.Texel(x, y));
    }
  return out;
}

void Image::Paste(const Image& src, int x0, int y0, bool rotate180) {
  const int w = src.Width(), h = src.Height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = rotate180 ? w - 1 - x : x;
      const int sy = rotate180 ? h - 1 - y : y;
      std::copy_n(src.Texel(sx, sy), 4, Texel(x0 + x, y0 + y));
    }
}

}  // namespace probebake
