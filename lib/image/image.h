#pragma once
// A linear RGBA float image, rows top to bottom (row 0 is the top of the stored image), texel
// centres at +0.5. Every reader decodes into this and every writer encodes from it, so the
// algorithms see one pixel format only.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "probebake/core/large_buffer.h"

namespace probebake {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

class Image {
 public:
  Image() = default;
  Image(int width, int height);

  int Width() const { return width_; }
  int Height() const { return height_; }
  bool Empty() const { return width_ == 0 || height_ == 0; }
  size_t TexelCount() const { return size_t(width_) * size_t(height_); }

  float* Texel(int x, int y) { return &data_[(size_t(y) * width_ + x) * 4]; }
  const float* Texel(int x, int y) const { return &data_[(size_t(y) * width_ + x) * 4]; }
  float* Data() { return data_.data(); }
  const float* Data() const { return data_.data(); }

  // Copies a w×h block starting at (x0, y0) of this image, optionally rotated 180 degrees.
  Image Crop(int x0, int y0, int w, int h, bool rotate180 = false) const;
  // Writes `src` into this image with its top-left corner at (x0, y0), optionally rotated 180°.
  void Paste(const Image& src, int x0, int y0, bool rotate180 = false);

 private:
  int width_ = 0, height_ = 0;
  std::vector<float, LargeBufferAllocator<float>> data_;
};

}  // namespace probebake
