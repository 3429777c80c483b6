#pragma once
// Windows against ringing. A truncated SH series of a map with a bright small source rings: its
// reconstruction goes negative away from the source. Scaling band l by a window factor w_l ≤ 1
// trades sharpness for positivity.
//   none     w_l = 1
//   hann     w_l = ½(1 + cos(π l / (L + 1)))     (L the highest band)
//   lanczos  w_l = sinc(π l / (L + 1))
//   auto     the window that makes the reconstruction non-negative over the whole sphere and keeps
//            the most of its peak: each of four one-parameter families (the two above with their
//            width W free, Filament's sinc⁴ with its cutoff, and the heat kernel e^(−t l(l+1))) is
//            bisected for its least smoothing that reaches ≥ 0, and the fixed hann and lanczos
//            windows compete too; a reconstruction that is already non-negative is left alone.
//            "Non-negative" means at least 1e-5 of the peak, a margin over the extremum search's error.
// The reconstruction that must be non-negative is that of the coefficients given: radiance, or
// irradiance if the caller passes irradiance coefficients.
#include <optional>
#include <string>

#include "probebake/sh/coeffs.h"
#include "probebake/sh/extrema.h"

namespace probebake {

enum class ShWindow { None, Hann, Lanczos, Auto };
std::optional<ShWindow> ParseShWindow(const std::string& name);
const char* ShWindowName(ShWindow window);

struct WindowedSh {
  ShCoeffs sh;
  std::array<double, 4> bandFactor{1, 1, 1, 1};
  std::string chosen;  // for auto: which window it settled on, e.g. "hann W=3.41"
  ShExtrema before, after;
  double peakKept = 1.0;  // after.peak / before.peak
};

WindowedSh ApplyShWindow(const ShCoeffs& sh, ShWindow window);

}  // namespace probebake
