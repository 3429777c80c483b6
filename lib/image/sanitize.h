#pragma once
// HDR input can hold NaN, ±Inf and negative values. NaN and Inf are never data: count them and
// replace them before any filter spreads them over their neighbours. Negative values are data to a
// linear resampling (DWAB noise, out-of-gamut colour conversions, direction or normal maps): they
// are kept or clamped as the caller says.
#include <cstdint>
#include <string>
#include <vector>

#include "probebake/image/image.h"

namespace probebake {

struct NonFiniteCounts {
  uint64_t nan = 0, inf = 0, negative = 0;  // texels with at least one such RGB channel
};

NonFiniteCounts CountBadTexels(const Image& image);
// Sets NaN and ±Inf values to 0 (`--nan zero`): an infinite texel would otherwise turn every
// footprint that touches it infinite.
void ReplaceNonFiniteTexels(Image& image);
// The same, and negative values to 0 too.
void ReplaceBadTexels(Image& image);

// What to do with NaN and Inf texels (`--nan`): set them to 0 with a warning, or refuse the file.
enum class NanPolicy : uint8_t { Zero, Fail };

// What to do with texels that have a negative channel (`convert --negative`): keep them (a
// resampling is linear: it must not alter data), clamp them to 0, or refuse the file. Radiance
// filters (SH projection, GGX chains, probe bakes) clamp: radiance cannot be negative, and their
// wide kernels would spread a negative lobe over many texels.
enum class NegativePolicy : uint8_t { Keep, Zero, Fail };

// Counts the bad texels of every image of a map, refuses NaN/Inf under NanPolicy::Fail and
// negatives under NegativePolicy::Fail (naming `name`), adds a warning for each kind found, and
// replaces NaN/Inf with 0, and negatives too under NegativePolicy::Zero.
NonFiniteCounts SanitizeTexels(std::vector<Image>& images, const std::string& name, NanPolicy policy, std::vector<std::string>& warnings,
                               NegativePolicy negative = NegativePolicy::Zero);

// Rec. 709 luminance statistics over texels in the domain (all texels unless a mask is given).
struct LuminanceStats {
  double min = 0, max = 0, mean = 0;
  uint64_t count = 0;
};
LuminanceStats MeasureLuminance(const Image& image, bool skipZeroAlpha);

inline double Luminance(const float* rgb) { return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]; }

}  // namespace probebake
