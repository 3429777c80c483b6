#include "probebake/prefilter/chain_auto.h"

#include <algorithm>
#include <cmath>

#include "probebake/prefilter/chain_error.h"
#include "probebake/prefilter/lobes.h"
#include "probebake/resample/resample.h"

namespace probebake {
namespace {

int CeilPowerOfTwo(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

EnvMap CubeAt(const EnvMap& map, int size) {
  return map.layout == Layout::Cube && map.Width() == size ? map : Resample(map, Layout::Cube, size, size);
}

// (1 − t) a + t b, texel by texel (a and b the same shape).
EnvMap Blend(const EnvMap& a, const EnvMap& b, double t) {
  EnvMap out = a;
  for (size_t f = 0; f < out.faces.size(); ++f) {
    float* o = out.faces[f].Data();
    const float* q = b.faces[f].Data();
    for (size_t k = 0; k < out.faces[f].TexelCount() * 4; ++k) o[k] = float((1.0 - t) * o[k] + t * q[k]);
  }
  return out;
}

}  // namespace

ChainSizeChoice AutoChainSize(const EnvMap& source, double target) {
  ChainSizeChoice c;
  const int own = source.layout == Layout::LatLong ? source.Width() / 4 : source.layout == Layout::Cube ? source.Width() : source.Width() / 2;
  c.resolution = std::clamp(CeilPowerOfTwo(std::max(own, 8)), 8, 8192);
  const EnvMap full = CubeAt(source, c.resolution);
  c.size = c.resolution;
  c.error = 0;
  for (int s = 8; s < c.resolution; s *= 2) {
    const double e = RelativeRmsDifference(CubeAt(CubeAt(source, s), c.resolution), full);
    if (e <= target) {
      c.size = s;
      c.error = e;
      break;
    }
    c.coarserError = e;
  }
  return c;
}

ChainLevelsChoice AutoChainLevels(const EnvMap& source, const PrefilterOptions& options, double target) {
  PrefilterOptions o = options;
  const int most = DefaultLevelCount(o.size);
  o.levels = most;
  const std::vector<EnvMap> full = PrefilterChain(source, o);
  ChainLevelsChoice c{most, 0.0, 0.0};
  for (int n = 2; n < most; ++n) {
    o.levels = n;
    const std::vector<EnvMap> chain = PrefilterChain(source, o);
    double worst = 0;
    for (int k = 0; k < most && worst <= target; ++k) {
      const double lod = LevelRoughness(k, most) * (n - 1);
      const int lo = std::min(int(lod), n - 2);
      const int size = full[k].Width();
      const EnvMap got = Blend(CubeAt(chain[lo], size), CubeAt(chain[lo + 1], size), lod - lo);
      worst = std::max(worst, RelativeRmsDifference(got, full[k]));
    }
    if (worst <= target) return {n, worst, c.fewerError};
    c.fewerError = worst;  // (the loop over levels stops at the first past the target: a lower bound)
  }
  return c;
}

}  // namespace probebake
