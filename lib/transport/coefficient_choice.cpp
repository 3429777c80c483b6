#include "probebake/transport/coefficient_choice.h"

#include <algorithm>
#include <cmath>

#include "probebake/core/error.h"

namespace probebake {
namespace {

// The Rec. 709 luminance of one RGB coefficient (named apart from adaptive_placement.cpp's, which
// shares a unity batch with this file in the sanitized build).
double ShLuminance(const ShRgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(std::lround(q * double(v.size() - 1))))];
}

}  // namespace

CoefficientChoice ChooseCoefficients(const std::vector<BakedProbe>& probes, double error) {
  std::vector<double> excess[4], noise;
  for (const BakedProbe& p : probes) {
    if (!p.valid) continue;
    if (p.sh.count != 16) throw Error("choosing coefficients needs probes baked with 16");
    const double l0 = std::abs(ShLuminance(p.sh.c[0]));
    if (!(l0 > 0)) continue;  // black: nothing to keep
    noise.push_back(p.noise);
    for (int l = 2; l <= 3; ++l) {
      double e2 = 0;
      for (int i = l * l; i < (l + 1) * (l + 1); ++i) e2 += ShLuminance(p.sh.c[i]) * ShLuminance(p.sh.c[i]);
      excess[l].push_back(std::sqrt(e2) / l0 - 3.0 * p.noise * std::sqrt(2.0 * l + 1.0));
    }
  }
  CoefficientChoice c;
  c.band2 = Percentile(excess[2], 0.95);
  c.band3 = Percentile(excess[3], 0.95);
  c.noise = Percentile(noise, 0.5);
  c.coeffs = c.band3 > error ? 16 : c.band2 > error ? 9 : 4;
  return c;
}

}  // namespace probebake
