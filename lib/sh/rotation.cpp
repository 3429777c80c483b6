#include "probebake/sh/rotation.h"

#include <glm/gtc/matrix_transform.hpp>

#include "probebake/core/gauss_legendre.h"

namespace probebake {

ShCoeffs RotateSh(const ShCoeffs& sh, const Mat3& rotation) {
  const int bands = ShBandCount(sh.count);
  const auto rule = SphereProductRule(2 * (bands - 1));
  const Mat3 inverse = glm::transpose(rotation);
  // Y(d) and Y(Rᵀ d) at every node, then M_l = Σ_q w_q Y_l(d_q) Y_l(Rᵀ d_q)ᵀ per band.
  std::vector<std::array<double, kMaxShCoeffs>> y(rule.size()), yr(rule.size());
  for (size_t q = 0; q < rule.size(); ++q) {
    EvalShBasis(rule[q].direction, sh.count, y[q].data());
    EvalShBasis(inverse * rule[q].direction, sh.count, yr[q].data());
  }
  ShCoeffs out;
  out.count = sh.count;
  for (int l = 0; l < bands; ++l) {
    const int first = l * l, n = 2 * l + 1;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        double m = 0.0;
        for (size_t q = 0; q < rule.size(); ++q) m += rule[q].weight * y[q][first + a] * yr[q][first + b];
        for (int ch = 0; ch < 3; ++ch) out.c[first + a][ch] += m * sh.c[first + b][ch];
      }
  }
  return out;
}

Mat3 RotationFromYawPitchRoll(double yawDegrees, double pitchDegrees, double rollDegrees) {
  auto axis = [](double degrees, const Vec3& a) { return Mat3(glm::rotate(glm::dmat4(1.0), degrees * kPi / 180.0, a)); };
  return axis(yawDegrees, {0, 1, 0}) * axis(pitchDegrees, {1, 0, 0}) * axis(rollDegrees, {0, 0, 1});
}

}  // namespace probebake
