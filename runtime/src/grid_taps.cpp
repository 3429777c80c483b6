#include "grid_taps.h"

namespace probebake::runtime {

std::array<GridTap, 8> GridTaps(const ProbeSetInfo& s, const Vec3& p, const std::function<bool(int i, int j, int k)>& valid) {
  // The cell and the fractions along each axis; p clamped into the box.
  int lo[3];
  double frac[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = 0;
    frac[a] = 0;
    const int n = s.counts[a];
    const double extent = s.max[a] - s.min[a];
    if (n == 1 || !(extent > 0)) continue;
    double g = (p[a] - s.min[a]) / extent * double(n - 1);
    g = g < 0 ? 0 : g > double(n - 1) ? double(n - 1) : g;
    lo[a] = int(g);
    if (lo[a] > n - 2) lo[a] = n - 2;
    frac[a] = g - lo[a];
  }
  std::array<GridTap, 8> taps;
  bool tapValid[8];
  double validSum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    int ijk[3];
    double w = 1;
    for (int a = 0; a < 3; ++a) {
      const int up = (corner >> a) & 1;
      ijk[a] = up && s.counts[a] > 1 ? lo[a] + 1 : lo[a];  // a one-probe axis has no upper neighbour (and frac 0)
      w *= up ? frac[a] : 1.0 - frac[a];
    }
    taps[corner] = {ijk[0], ijk[1], ijk[2], w};
    tapValid[corner] = w > 0 && valid(ijk[0], ijk[1], ijk[2]);
    if (tapValid[corner]) validSum += w;
  }
  if (validSum > 0)
    for (int corner = 0; corner < 8; ++corner) taps[corner].weight = tapValid[corner] ? taps[corner].weight / validSum : 0.0;
  return taps;
}

}  // namespace probebake::runtime
