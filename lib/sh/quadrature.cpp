#include "sh/quadrature.h"
#include "sphere/cube.h"

namespace probebake {
namespace {

// Fejér's first rule on [−1, 1] with nodes cos(π(j + ½)/n): w_j = (2/n)(1 − 2 Σ_k cos(2kθ_j)/(4k² − 1)).
std::vector<double> FejerWeights(int n) {
  std::vector<double> w(n);
  for (int j = 0; j < n; ++j) {
    const double theta = kPi * (j + 0.5) / n, c2 = std::cos(2 * theta);
    double prev = 1.0, cur = c2, sum = 0.0;  // cos(2kθ) by the Chebyshev recurrence
    for (int k = 1; k <= n / 2; ++k) {
      sum += cur / (4.0 * k * k - 1.0);
      const double next = 2.0 * c2 * cur - prev;
      prev = cur;
      cur = next;
    }
    w[j] = 2.0 / n * (1.0 - 2.0 * sum);
  }
  return w;
}

// The midpoint rule's Euler–Maclaurin end correction, ∫ ≈ h Σ g_k + (h²/24)(g'(b) − g'(a)) with
// g' from one-sided differences: weights 1 + 1/24 on the end texels, 1 − 1/24 next to them. On a
// cube face g = f·J is smooth up to the edge but its derivative does not vanish there.
double EndCorrection(int k, int n) {
  if (n < 4) return 1.0;
  if (k == 0 || k == n - 1) return 1.0 + 1.0 / 24.0;
  if (k == 1 || k == n - 2) return 1.0 - 1.0 / 24.0;
  return 1.0;
}

}  // namespace

QuadratureWeights::QuadratureWeights(Layout layout, int width, int height)
    : kind_(Kind::SolidAngle), width_(width), omega_(layout, width, height) {
  if (layout == Layout::LatLong) {
    kind_ = Kind::PerRow;
    values_ = FejerWeights(height);
    for (double& v : values_) v *= kTwoPi / width;
  } else if (layout == Layout::Cube) {
    kind_ = Kind::PerFaceTexel;
    values_.resize(size_t(width) * height);
    double sum = 0.0;
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i) {
        const double v = CubeJacobian(width, i + 0.5, j + 0.5) * EndCorrection(i, width) * EndCorrection(j, height);
        values_[size_t(j) * width + i] = v;
        sum += v;
      }
    for (double& v : values_) v *= kFourPi / (6.0 * sum);
  }
}

}  // namespace probebake
