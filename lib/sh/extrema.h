#pragma once
// The minimum and maximum of a reconstruction Σ c_i Y_i(d) over the whole sphere: a spherical
// Fibonacci grid fine enough for band 3 (spacing ~0.08 rad, a band-3 lobe is ~1 rad wide), then
// gradient steps on the sphere from the best four grid points of each objective.
#include "probebake/sh/coeffs.h"

namespace probebake {

struct ShExtrema {
  double minimum = 0;  // over every direction and every channel
  Vec3 minimumAt{0, 0, 1};
  double peak = 0;  // the largest Rec. 709 luminance
  Vec3 peakAt{0, 0, 1};
};

ShExtrema FindShExtrema(const ShCoeffs& sh);

}  // namespace probebake
