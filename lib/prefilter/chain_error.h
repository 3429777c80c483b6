#pragma once
// The one error measure of the roughness chains' accuracy figures (tests, benchmarks, README):
// the solid-angle-weighted relative RMS over R, G and B of a level against its reference,
//   sqrt( Σ_T Ω_T Σ_c (got − want)² / Σ_T Ω_T Σ_c want² ),
// the RMS difference relative to the reference level's own RMS radiance.
#include "probebake/sphere/env_map.h"

namespace probebake {

// With `referenceStride` > 1, over the texels a PrefilterChainReference of that stride computes.
double RelativeRmsDifference(const EnvMap& got, const EnvMap& want, int referenceStride = 1);

}  // namespace probebake
