#pragma once
// Roughness mip chains: level k of a cube holds the environment convolved with the lobe of
// roughness r_k = k/(N − 1) (lobes.h). Level 0 is the mirror: the source resampled to the base
// size by its footprint. Each texel of a rougher level is, by default, the normalised convolution
// of the base with the lobe, computed over a hierarchy of the base's texels to a tolerance
// (lobe_convolution.h): deterministic, within 1% relative RMS of the exact sum over every texel.
//
// With `samples` > 0 it is instead a sum of that many lobe samples (a Hammersley set) of a pyramid
// of the base cube. With filtered importance sampling (Křivánek & Colbert 2008) each sample reads
// the pyramid at the level whose texels cover the sample's share of the lobe,
// lod = ½ log2(Ω_s / Ω_p) + 1 with Ω_s = 1/(M pdf) and Ω_p the base texel's mean solid angle,
// so a small bright source is spread over the samples that see it instead of lighting a few of
// them: no speckles. Without it every sample reads the base (the failure case, for comparison).
#include <vector>

#include "probebake/prefilter/lobes.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

// τ of lobe_convolution.h: each node kept whole moves a texel by at most this fraction of the
// map's mean radiance. This keeps every level of the corpus within 1% relative RMS of the exact
// convolution (tests/prefilter/prefilter_corpus_test.cpp).
inline constexpr double kDefaultPrefilterTolerance = 0.004;
// From this tolerance up, level 0 is the fast conversion (ResampleQuality::Fast: bilinear taps,
// not the exact footprint mean; 1–14% relative RMS at the default size), so that the coarse
// settings are fast as a whole: the exact level 0 was nine tenths of such a run's time.
// Every level above 0 is still the convolution of that level 0.
inline constexpr double kFastBaseTolerance = 0.1;

struct PrefilterOptions {
  LobeModel model = LobeModel::Ggx;
  int size = 256;                                 // level 0's face edge
  int levels = 0;                                 // 0: DefaultLevelCount(size)
  int samples = 0;                                // 0: the convolution over the texel hierarchy; else lobe samples per texel
  double tolerance = kDefaultPrefilterTolerance;  // of the convolution
  bool filteredImportance = true;                 // of the samples
};

// Down to 4×4 faces: below that a face cannot hold the roughest lobe's shape anyway, and r = 1
// changes the result no further.
int DefaultLevelCount(int size);

// The chain, level 0 first; `source` is any layout. Level 0 is the exact footprint mean, or the
// fast conversion with `samples` = 0 and `tolerance` ≥ kFastBaseTolerance.
std::vector<EnvMap> PrefilterChain(const EnvMap& source, const PrefilterOptions& options);

// The exact convolution of every level: Σ_T L_T w(n, d_T) Ω_T / Σ_T w Ω_T over every texel of the
// base cube `base` (level 0). Slow: for small sizes and the tests. With `stride` > 1 only the
// texels on a grid of every stride-th row and column (i, j ≡ stride/2 mod stride) of faces wider
// than 32 texels are computed, the rest left 0: enough to measure an error at large sizes.
std::vector<EnvMap> PrefilterChainReference(const EnvMap& base, const PrefilterOptions& options, int stride = 1);
// Whether texel (i, j) of a level with `size`² faces is computed by a reference of `stride`.
inline bool OnReferenceGrid(int size, int stride, int i, int j) {
  return size <= 32 || stride <= 1 || (i % stride == stride / 2 && j % stride == stride / 2);
}

// Irradiance as the radiance of a white Lambertian surface, E(n)/π, on a cube of `size`: through
// 9 SH coefficients, or by brute force over every texel of `source`.
enum class IrradianceMethod : uint8_t { Sh9, BruteForce };
EnvMap IrradianceCube(const EnvMap& source, int size, IrradianceMethod method);

}  // namespace probebake
