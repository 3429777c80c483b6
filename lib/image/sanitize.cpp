#include "probebake/image/sanitize.h"

#include <cmath>
#include <limits>

#include "probebake/core/error.h"

namespace probebake {

NonFiniteCounts CountBadTexels(const Image& image) {
  NonFiniteCounts counts;
  const float* p = image.Data();
  for (size_t t = 0; t < image.TexelCount(); ++t, p += 4) {
    bool nan = false, inf = false, neg = false;
    for (int c = 0; c < 3; ++c) {
      nan |= std::isnan(p[c]);
      inf |= std::isinf(p[c]);
      neg |= p[c] < 0.0f && !std::isinf(p[c]);
    }
    counts.nan += nan;
    counts.inf += inf;
    counts.negative += neg;
  }
  return counts;
}

void ReplaceNonFiniteTexels(Image& image) {
  float* p = image.Data();
  for (size_t t = 0; t < image.TexelCount(); ++t, p += 4)
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c])) p[c] = 0.0f;
    }
}

void ReplaceBadTexels(Image& image) {
  float* p = image.Data();
  for (size_t t = 0; t < image.TexelCount(); ++t, p += 4)
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c]) || p[c] < 0.0f) p[c] = 0.0f;
    }
}

NonFiniteCounts SanitizeTexels(std::vector<Image>& images, const std::string& name, NanPolicy policy, std::vector<std::string>& warnings,
                               NegativePolicy negative) {
  NonFiniteCounts bad;
  for (const Image& image : images) {
    const NonFiniteCounts c = CountBadTexels(image);
    bad.nan += c.nan;
    bad.inf += c.inf;
    bad.negative += c.negative;
  }
  if (bad.nan || bad.inf) {
    const std::string counts = std::to_string(bad.nan) + " NaN and " + std::to_string(bad.inf) + " Inf texels";
    if (policy == NanPolicy::Fail) throw Error("'" + name + "' has " + counts + " (--nan fail)");
    warnings.push_back("'" + name + "' has " + counts + "; set to 0 (--nan zero)");
  }
  if (bad.negative) {
    const std::string counts = "'" + name + "' has " + std::to_string(bad.negative) + " texels with negative values";
    switch (negative) {
      case NegativePolicy::Fail: throw Error(counts + " (--negative fail)");
      case NegativePolicy::Keep: warnings.push_back(counts + "; kept, as a resampling must not alter data (--negative zero clamps them to 0)"); break;
      case NegativePolicy::Zero:
        warnings.push_back(counts +
                           "; clamped to 0: radiance cannot be negative (they are compression noise or "
                           "out-of-gamut colour), and filtering would spread them over their neighbours");
        break;
    }
  }
  // (A second pass over every texel only when there is something to replace: most maps are clean.)
  if (negative == NegativePolicy::Zero && (bad.nan || bad.inf || bad.negative))
    for (Image& image : images) ReplaceBadTexels(image);
  else if (negative != NegativePolicy::Zero && (bad.nan || bad.inf))
    for (Image& image : images) ReplaceNonFiniteTexels(image);
  return bad;
}

LuminanceStats MeasureLuminance(const Image& image, bool skipZeroAlpha) {
  LuminanceStats s;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  double sum = 0;
  const float* p = image.Data();
  for (size_t t = 0; t < image.TexelCount(); ++t, p += 4) {
    if (skipZeroAlpha && p[3] == 0.0f) continue;
    const double y = Luminance(p);
    if (!std::isfinite(y)) continue;
    s.min = std::min(s.min, y);
    s.max = std::max(s.max, y);
    sum += y;
    ++s.count;
  }
  if (s.count) s.mean = sum / double(s.count);
  else s.min = s.max = 0;
  return s;
}

}  // namespace probebake
