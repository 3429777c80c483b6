#pragma once
// The ranges of every bake setting, in one table that both the bake description
// (formats/bake_description.cpp) and the command line (bake/cmd_probes.cpp, bake/scene_flags.cpp,
// bake/cmd_capture.cpp) check against, so that neither accepts what the other rejects. The
// upper bounds keep a bake finite in 32-bit floats and Embree's coordinates well inside float
// range; values past them are rejected up front rather than baked into NaN or Inf.
#include <string>

#include "probebake/core/math.h"

namespace probebake {

// Each check names its own setting: the description's key (formats/bake_description.cpp) or the
// flag (bake/), so that only bake/ speaks flag names.
struct SettingLimit {
  double lo, hi;
};

namespace limits {
inline constexpr SettingLimit kRays{4, 1 << 24};
inline constexpr SettingLimit kMaxRays{4, 1 << 24};
inline constexpr SettingLimit kCacheRays{0, 65536};
inline constexpr SettingLimit kBounces{0, 64};
inline constexpr SettingLimit kBackfaceThreshold{0, 1};
inline constexpr SettingLimit kNoiseTarget{0, 1000};
inline constexpr SettingLimit kSeed{0, 9.2e18};  // below 2^63
inline constexpr SettingLimit kStoreSize{2, 256};
inline constexpr SettingLimit kStoreSamples{1, 65536};
inline constexpr SettingLimit kCaptureSize{1, 4096};
inline constexpr SettingLimit kCaptureSamples{1, 65536};
// Lobe samples of a chain's importance sampler; 0 is the default convolution (prefilter/lobe_convolution.h).
inline constexpr SettingLimit kPrefilterSamples{0, 1 << 20};
// Multiplier of the environment map, and radiance of a colour environment or ambient, in nits
// (the Sun's disc is about 1.6e9).
inline constexpr SettingLimit kSkyIntensity{0, 1e9};
inline constexpr SettingLimit kSkyRotation{-1e6, 1e6};
inline constexpr SettingLimit kRadiance{0, 1e12};
// A probe's or a capture's coordinates and a grid's corners, in metres: |x| up to 1e18.
inline constexpr SettingLimit kCoordinate{-1e18, 1e18};
// A light's intensity (candela or lux) and each colour component.
inline constexpr double kLightIntensityMax = 1e15;
}  // namespace limits

bool WithinLimit(double value, const SettingLimit& limit);  // false for NaN
// "must be between 4 and 16777216"
std::string LimitText(const SettingLimit& limit);

// Throws UsageError "FLAG: (x, y, z) is outside ..." when a coordinate is not finite or past
// limits::kCoordinate.
void CheckPosition(const Vec3& p, const std::string& what);

}  // namespace probebake
