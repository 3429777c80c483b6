#include "probebake/resample/polar_longitude_levels_detail.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace probebake {

PolarLongitudeLevels::PolarLongitudeLevels(const EnvSampler& sampler, int cubeSize) : sampler_(sampler) {
  const Image& map = sampler.Map().faces[0];
  const int w = map.Width(), h = map.Height();
  const double rowHeight = kPi / h, columnWidth = kTwoPi / w;
  int width = w;
  while (width % 4 == 0 && width / 2 >= 8) {
    const int level = int(caps_.size()) + 1;
    // Texels read this level where sin θ ≤ bound at their centre (LevelFor); their taps reach
    // ≤ √2/n farther in angle (half a ±Y texel's diagonal), and a bilinear tap one row below.
    const double bound = kWidthOfTexel * rowHeight / (double(1 << level) * columnWidth);
    int rows = bound >= 1.0 ? h : int(std::ceil((std::asin(bound) + 1.5 / cubeSize) / rowHeight)) + 2;
    if (!caps_.empty()) rows = std::min(rows, caps_.back().rows);
    if (2 * rows >= h) rows = h;  // the caps would meet: one cap, the whole level
    // The centres whose taps stay inside the caps (by construction those of sin θ ≤ bound, unless a
    // finer level's caps cut the rows): LevelFor holds texels beyond it to a finer level.
    const double reach = (rows - 2) * rowHeight - 1.5 / cubeSize;
    const double sinLimit = rows == h ? 2.0 : reach <= 0.0 ? -1.0 : std::sin(std::min(reach, 0.5 * kPi));
    Cap cap{width / 2, rows, bound, sinLimit, Image(width / 2, rows), Image(width / 2, rows == h ? 0 : rows)};
    for (int r = 0; r < rows; ++r) {
      for (const bool bottom : {false, true}) {
        if (bottom && rows == h) break;
        const int j = bottom ? h - rows + r : r;
        const float* in = caps_.empty() ? map.Texel(0, j) : Row(int(caps_.size()), j);
        float* out = (bottom ? cap.bottom : cap.top).Texel(0, r);
        for (int i = 0; i < cap.width; ++i, in += 8, out += 4) {
          for (int c = 0; c < 3; ++c) out[c] = 0.5f * (in[c] + in[c + 4]);
          out[3] = 1.0f;
        }
      }
    }
    caps_.push_back(std::move(cap));
    width /= 2;
  }
}

int PolarLongitudeLevels::LevelFor(double sinTheta, double omega) const {
  if (caps_.empty() || sinTheta > caps_[0].bound) return 0;  // most texels: far from the poles
  const Image& map = sampler_.Map().faces[0];
  const double width0 = (kTwoPi / map.Width()) * sinTheta, target = kWidthOfTexel * std::min(kPi / map.Height(), std::sqrt(omega));
  int level = 0;
  for (double width = 2.0 * width0; level < int(caps_.size()) && width <= target && sinTheta <= caps_[size_t(level)].sinLimit; width *= 2.0) ++level;
  return level;
}

}  // namespace probebake
