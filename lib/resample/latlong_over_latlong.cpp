#include "probebake/resample/latlong_over_latlong.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "probebake/core/error.h"
#include "probebake/sphere/texel_loop.h"

namespace probebake {
namespace {

// The overlaps of output cell k, [k·n/m, (k + 1)·n/m] in input units, with the input cells [i, i + 1].
struct Overlap {
  int first, last;  // input cells, inclusive
  double lo, hi;    // the output cell in input units
};
Overlap CellOverlap(int k, int n, int m) {
  const double scale = double(n) / m, lo = k * scale, hi = (k + 1) * scale;
  return {std::clamp(int(std::floor(lo)), 0, n - 1), std::clamp(int(std::ceil(hi)) - 1, 0, n - 1), lo, hi};
}

}  // namespace

void LatLongOverLatLong(const EnvMap& in, EnvMap& out) {
  PROBEBAKE_CHECK(in.layout == Layout::LatLong && out.layout == Layout::LatLong, "lat-long over lat-long: both maps must be lat-long");
  const int w = in.Width(), h = in.Height(), ow = out.Width(), oh = out.Height();
  // Per output column, its input columns and their shares of its longitude range (CSR).
  std::vector<int> start(size_t(ow) + 1, 0), column;
  std::vector<double> share;
  for (int k = 0; k < ow; ++k) {
    const Overlap o = CellOverlap(k, w, ow);
    for (int i = o.first; i <= o.last; ++i) {
      const double part = std::min(o.hi, i + 1.0) - std::max(o.lo, double(i));
      if (part <= 0.0) continue;
      column.push_back(i);
      share.push_back(part / (o.hi - o.lo));
    }
    start[size_t(k) + 1] = int(column.size());
  }
  const Image& src = in.faces[0];
  Image& dst = out.faces[0];
  ForEachMapRow(1, oh, [&](int, int row) {
    // The output row's input rows, each weighted by its band of cos θ inside the output row.
    const Overlap o = CellOverlap(row, h, oh);
    std::vector<double> sum(size_t(ow) * 3, 0.0);
    double total = 0.0;
    for (int j = o.first; j <= o.last; ++j) {
      const double a = std::max(o.lo, double(j)), b = std::min(o.hi, j + 1.0);
      if (b <= a) continue;
      const double band = std::cos(kPi * a / h) - std::cos(kPi * b / h);
      total += band;
      for (int k = 0; k < ow; ++k) {
        double r = 0.0, g = 0.0, bl = 0.0;
        for (int e = start[size_t(k)]; e < start[size_t(k) + 1]; ++e) {
          const float* t = src.Texel(column[size_t(e)], j);
          r += share[size_t(e)] * t[0];
          g += share[size_t(e)] * t[1];
          bl += share[size_t(e)] * t[2];
        }
        double* s = &sum[size_t(k) * 3];
        s[0] += band * r;
        s[1] += band * g;
        s[2] += band * bl;
      }
    }
    for (int k = 0; k < ow; ++k) {
      float* t = dst.Texel(k, row);
      for (int c = 0; c < 3; ++c) t[c] = float(sum[size_t(k) * 3 + c] / total);
      t[3] = 1.0f;
    }
  });
}

}  // namespace probebake
