#pragma once
// The ranges of every bake setting, in one table that both the bake description
// (formats/bake_description.cpp) and the command line (bake/cmd_probes.cpp, bake/scene_flags.cpp,
// bake/cmd_capture.cpp) check against, so that neither accepts what the other rejects. The
// upper bounds keep a bake finite in 32-bit floats and Embree's coordinates well inside float
// range; values past them are rejected up front rather than baked into NaN or Inf.
#include <string>

#include "probebake/core/math.h"

namespace probebake {

struct SettingLimit {
  const char* key;   // in the bake description
  const char* flag;  // on the command line
  double lo, hi;
};

namespace limits {
inline constexpr SettingLimit kRays{"rays", "--rays", 4, 1 << 24};
inline constexpr SettingLimit kMaxRays{"max_rays", "--max-rays", 4, 1 << 24};
inline constexpr SettingLimit kCacheRays{"cache_rays", "--cache-rays", 0, 65536};
inline constexpr SettingLimit kBounces{"bounces", "--bounces", 0, 64};
inline constexpr SettingLimit kBackfaceThreshold{"backface_threshold", "--backface-threshold", 0, 1};
inline constexpr SettingLimit kNoiseTarget{"noise_target", "--noise-target", 0, 1000};
inline constexpr SettingLimit kSeed{"seed", "--seed", 0, 9.2e18};  // below 2^63
inline constexpr SettingLimit kStoreSize{"", "--store-size", 2, 256};
inline constexpr SettingLimit kStoreSamples{"", "--store-samples", 1, 65536};
inline constexpr SettingLimit kCaptureSize{"", "--size", 1, 4096};
inline constexpr SettingLimit kCaptureSamples{"", "--samples", 1, 65536};
// Lobe samples of a chain's importance sampler; 0 is the default convolution (prefilter/lobe_convolution.h).
inline constexpr SettingLimit kPrefilterSamples{"", "--prefilter-samples", 0, 1 << 20};
// Multiplier of the environment map, and radiance of a colour environment or ambient, in nits
// (the Sun's disc is about 1.6e9).
inline constexpr SettingLimit kSkyIntensity{"environment.intensity", "--sky-intensity", 0, 1e9};
inline constexpr SettingLimit kSkyRotation{"environment.rotation", "--sky-rotation", -1e6, 1e6};
inline constexpr SettingLimit kRadiance{"color", "--sky-color / --ambient", 0, 1e12};
// A probe's or a capture's coordinates and a grid's corners, in metres: |x| up to 1e18.
inline constexpr SettingLimit kCoordinate{"position", "--points / --grid / --at", -1e18, 1e18};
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
