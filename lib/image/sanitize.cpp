#include "image/sanitize.h"

#include <cmath>
#include <limits>

namespace probebake {

NonFiniteCounts CountBadTexels(const Image& image) {
  NonFiniteCounts counts;
  const float* p = image.Data();
  for (size_t t = 0; t < image.TexelCount(); ++t, p += 4) {
    bool nan = false, inf = false, neg = false;
    for (int c = 0; c < 3; ++c) {
      nan |= std::isnan(p[c]);
      inf |= std::isinf(p[c]);
      neg |= p[c] < 0.0f && !std::isinf(p[c]);
    }
    counts.nan += nan;
    counts.inf += inf;
    counts.negative += neg;
  }
  return counts;
}

void ReplaceBadTexels(Image& image) {
  float* p = image.Data();
  for (size_t t = 0; t < image.TexelCount(); ++t, p += 4)
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c]) || p[c] < 0.0f) p[c] = 0.0f;
    }
}

LuminanceStats MeasureLuminance(const Image& image, bool skipZeroAlpha) {
  LuminanceStats s;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  double sum = 0;
  const float* p = image.Data();
  for (size_t t = 0; t < image.TexelCount(); ++t, p += 4) {
    if (skipZeroAlpha && p[3] == 0.0f) continue;
    const double y = Luminance(p);
    if (!std::isfinite(y)) continue;
    s.min = std::min(s.min, y);
    s.max = std::max(s.max, y);
    sum += y;
    ++s.count;
  }
  if (s.count) s.mean = sum / double(s.count);
  else s.min = s.max = 0;
  return s;
}

}  // namespace probebake
