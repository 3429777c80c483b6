#pragma once
// Private to lib/resample (not installed: its lookup returns SSE's __m128, inline per tap).
#include <xmmintrin.h>

#include <vector>

#include "probebake/core/math.h"
#include "probebake/sphere/sampler_detail.h"

namespace probebake {

// Box means of a lat-long in longitude only, for the fast conversion's polar texels: level L has
// W / 2^L columns, each the mean of 2^L adjacent texels of its row (one θ, so every row keeps its
// energy exactly), level 0 the map itself. Near a pole a lat-long texel is far narrower than tall
// (its width is sin θ times its height, for W = 2H), so a cube texel there covers a few rows but
// hundreds of columns: read from a level whose texels are still narrower than the cube texel, it
// needs a few taps where the map itself needed k² ≈ ρ, two arctangents each (issue 14: those taps
// were 63% of a conversion's time). A level is kept only for the polar rows whose texels read it,
// plus the rows their taps reach (two caps of rows per level: a whole level costs more to fault in
// than the taps it saves). Levels stop at 8 columns, or where a level's width would be odd.
class PolarLongitudeLevels {
 public:
  // A texel reads level L where its lat-long texels, 2^L wide, stay within this fraction of its own
  // size (or of a row's height, if smaller). A half kept the corpus' error about where the taps on
  // the map itself had it (ResampleFast.CorpusNearTheExactMean: esplanade 0.082 → 0.093 at 128²,
  // 0.021 → 0.007 at 16²), and the conversion as fast as cmft's; the whole size took 12% fewer
  // instructions but blurred suns near the zenith (esplanade 0.14, bridge 0.063 → 0.11).
  static constexpr double kWidthOfTexel = 0.5;

  PolarLongitudeLevels(const EnvSampler& sampler, int cubeSize);

  // The level a texel of solid angle `omega` whose centre is at sin θ reads.
  int LevelFor(double sinTheta, double omega) const;

  // The bilinear lookup of a level at lat-long coordinates (u, v) in [0, 1]: level 0 the sampler's
  // (the same bits as before the levels), the others with columns wrapped and the row across a
  // pole half a turn away, as the sampler's border has them.
  __m128 Bilinear(int level, double u, double v) const {
    if (level > 0) return LevelBilinear(level, u, v);
    return sampler_.BilinearRgbaInlined(TexelPoint{0, u * sampler_.Map().Width(), v * sampler_.Map().Height()});
  }
  // No texel centred at a larger sin θ reads a level (the side faces' fast path: none does).
  double MaxSinThetaReadingLevels() const { return caps_.empty() ? -1.0 : std::min(caps_[0].sinLimit, caps_[0].bound); }

 private:
  __m128 LevelBilinear(int level, double u, double v) const {
    const int h = sampler_.Map().Height();
    const int w = caps_[size_t(level - 1)].width;
    const double px = std::clamp(u * w - 0.5, -1.0, double(w)), py = std::clamp(v * h - 0.5, -1.0, double(h));
    const int x0 = int(px + 1.0) - 1, y0 = int(py + 1.0) - 1;  // floor: px, py ≥ −1
    const float fx = float(px - x0), fy = float(py - y0);
    const __m128 a = _mm_loadu_ps(Texel(level, x0, y0)), b = _mm_loadu_ps(Texel(level, x0 + 1, y0));
    const __m128 c = _mm_loadu_ps(Texel(level, x0, y0 + 1)), d = _mm_loadu_ps(Texel(level, x0 + 1, y0 + 1));
    const __m128 vx = _mm_set1_ps(fx), vy = _mm_set1_ps(fy);
    const __m128 top = _mm_add_ps(a, _mm_mul_ps(vx, _mm_sub_ps(b, a)));
    const __m128 bottom = _mm_add_ps(c, _mm_mul_ps(vx, _mm_sub_ps(d, c)));
    return _mm_add_ps(top, _mm_mul_ps(vy, _mm_sub_ps(bottom, top)));
  }

  struct Cap {
    int width, rows;
    double bound;       // sin θ of the centres whose texels are narrow enough to read this level
    double sinLimit;    // LevelFor's: the largest sin θ of a texel centre whose taps the caps hold
    Image top, bottom;  // rows 0 … rows − 1, and H − rows … H − 1 (none when top holds every row)
  };
  // Row j of level L ≥ 1 (which the caps hold: the bound above guarantees it).
  const float* Row(int level, int j) const {
    const Cap& cap = caps_[size_t(level - 1)];
    return j < cap.rows ? cap.top.Texel(0, j) : cap.bottom.Texel(0, j - (sampler_.Map().Height() - cap.rows));
  }
  // Texel (x, y) of level L ≥ 1 for x in [−1, W_L] and y in [−1, H]: columns wrap; the row above
  // the top (below the bottom) is the first (last) row half a turn away.
  const float* Texel(int level, int x, int y) const {
    const int w = caps_[size_t(level - 1)].width, h = sampler_.Map().Height();
    if (y < 0 || y >= h) {
      y = y < 0 ? 0 : h - 1;
      x += w / 2;
    }
    x = x < 0 ? x + w : x >= w ? x - w : x;
    return Row(level, y) + size_t(x) * 4;
  }

  const EnvSampler& sampler_;
  std::vector<Cap> caps_;  // levels 1, 2, …
};

}  // namespace probebake
