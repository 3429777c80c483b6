#include "probebake/prefilter/dfg.h"

#include <algorithm>

#include "probebake/core/low_discrepancy.h"
#include "probebake/prefilter/lobes.h"

namespace probebake {

double SmithVisibility(double nv, double nl, double alpha) {
  const double a2 = alpha * alpha;
  const double gv = nl * std::sqrt(nv * nv * (1.0 - a2) + a2), gl = nv * std::sqrt(nl * nl * (1.0 - a2) + a2);
  return 0.5 / (gv + gl);
}

Vec2 DfgTerms(double nv, double roughness, int samples) {
  nv = std::clamp(nv, 1e-4, 1.0);
  const double alpha = std::max(GgxAlpha(roughness), 1e-4);
  const Vec3 v{std::sqrt(1.0 - nv * nv), 0.0, nv};
  double a = 0, b = 0;
  for (int m = 0; m < samples; ++m) {
    // Hammersley point; h from D(h)(n·h) about n = +Z.
    const double u1 = (m + 0.5) / samples, u2 = RadicalInverse(uint32_t(m));
    const double a2 = alpha * alpha, c = std::sqrt((1.0 - u2) / (1.0 + (a2 - 1.0) * u2)), s = std::sqrt(1.0 - c * c);
    const Vec3 h{s * std::cos(kTwoPi * u1), s * std::sin(kTwoPi * u1), c};
    const double vh = glm::dot(v, h);
    const Vec3 l = 2.0 * vh * h - v;
    if (l.z <= 0.0 || vh <= 0.0) continue;
    // f (n·l) / pdf with pdf(l) = D (n·h) / (4 v·h): 4 V (n·l) (v·h) / (n·h).
    const double g = 4.0 * SmithVisibility(nv, l.z, alpha) * l.z * vh / c;
    const double fc = std::pow(1.0 - vh, 5.0);
    a += (1.0 - fc) * g;
    b += fc * g;
  }
  return {a / samples, b / samples};
}

}  // namespace probebake
