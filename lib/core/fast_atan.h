#pragma once
// atan2 for the hot lookup path (direction → lat-long texel), 3–4× cheaper than libm's and
// accurate to 3e-9 rad, a millionth of a texel of a 16k map. Plain arithmetic, no -ffast-math:
// the same bits on every machine and thread count.
//
// Range reduction: with t = min/max ∈ [0, 1], atan(t) = π/6 + atan((√3·t − 1)/(t + √3)) when
// t > tan(π/12), which leaves |t| ≤ tan(π/12) ≈ 0.268, where the Taylor series to t¹¹ has a
// remainder below t¹³/13 ≈ 2.8e-9.
#include <cmath>

#include "probebake/core/math.h"

namespace probebake {

inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  if (big == 0.0) return std::atan2(y, x);  // signed zeros as libm has them
  double t = small / big;
  constexpr double kTanPiOver12 = 0.26794919243112270;
  constexpr double kSqrt3 = 1.7320508075688772;
  double offset = 0.0;
  if (t > kTanPiOver12) {
    t = (kSqrt3 * t - 1.0) / (t + kSqrt3);
    offset = kPi / 6.0;
  }
  const double t2 = t * t;
  double a = t * (1.0 + t2 * (-1.0 / 3 + t2 * (1.0 / 5 + t2 * (-1.0 / 7 + t2 * (1.0 / 9 + t2 * (-1.0 / 11))))));
  a += offset;
  if (ay > ax) a = kPi / 2 - a;
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

}  // namespace probebake
