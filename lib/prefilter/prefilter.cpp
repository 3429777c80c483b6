#include "probebake/prefilter/prefilter.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "probebake/core/error.h"
#include "probebake/core/low_discrepancy.h"
#include "probebake/prefilter/lobe_convolution.h"
#include "probebake/resample/resample.h"
#include "probebake/sh/projection.h"
#include "probebake/sphere/sampler_detail.h"

namespace probebake {
namespace {

int LevelSize(int size, int level) { return std::max(1, size >> level); }

// Fills every texel of a cube level from its centre direction (and, if `value` takes them, its column and row).
template <typename F>
EnvMap ForEachTexel(int size, F value) {
  EnvMap out = MakeEnvMap(Layout::Cube, size, size);
  for (int face = 0; face < 6; ++face)
    tbb::parallel_for(0, size, [&](int j) {
      for (int i = 0; i < size; ++i) {
        const Vec3 n = TexelPointToDirection(Layout::Cube, size, size, {face, i + 0.5, j + 0.5});
        Vec3 v;
        if constexpr (std::is_invocable_v<F, const Vec3&, int, int>) v = value(n, i, j);
        else v = value(n);
        float* t = out.faces[face].Texel(i, j);
        t[0] = float(v.x);
        t[1] = float(v.y);
        t[2] = float(v.z);
        t[3] = 1.0f;
      }
    });
  return out;
}

}  // namespace

int DefaultLevelCount(int size) {
  int levels = 1;
  while ((size >> levels) >= 4) ++levels;
  return levels;
}

namespace {

// The chain from lobe samples of the base's pyramid (prefilter.h); `base` becomes level 0.
std::vector<EnvMap> SampledChain(EnvMap base, int levels, const PrefilterOptions& o) {
  // The pyramid of the base cube, each level the footprint mean of the one above.
  std::vector<EnvMap> pyramid;
  pyramid.push_back(std::move(base));
  while (pyramid.back().Width() > 1) {
    const int s = pyramid.back().Width() / 2;
    pyramid.push_back(Resample(pyramid.back(), Layout::Cube, s, s));
  }
  std::vector<EnvSampler> samplers;
  samplers.reserve(pyramid.size());
  for (const EnvMap& m : pyramid) samplers.emplace_back(m);
  const double baseTexelOmega = kFourPi / (6.0 * o.size * o.size);
  const int top = int(pyramid.size()) - 1;
  std::vector<std::pair<double, double>> hammersley(o.samples);
  for (int m = 0; m < o.samples; ++m) hammersley[m] = {(m + 0.5) / o.samples, RadicalInverse(uint32_t(m))};

  std::vector<EnvMap> chain(1);  // level 0 is the pyramid's base, moved in once nothing samples it
  for (int k = 1; k < levels; ++k) {
    const double alpha = GgxAlpha(LevelRoughness(k, levels));
    // The lobe samples are the same for every texel in the lobe's own frame: drawn, weighted and
    // given their pyramid level once per level, then turned into each texel's frame.
    struct Tap {
      Vec3 local;
      double weight;
      int level;
      double blend;  // towards level + 1
    };
    std::vector<Tap> taps;
    for (const auto& [u1, u2] : hammersley) {
      const LobeSample s = SampleLobe(o.model, alpha, {0, 0, 1}, u1, u2);
      if (s.weight <= 0.0 || s.pdf <= 0.0) continue;
      double lod = 0.0;
      if (o.filteredImportance) lod = std::clamp(0.5 * std::log2(1.0 / (o.samples * s.pdf * baseTexelOmega)) + 1.0, 0.0, double(top));
      const int l0 = int(lod);
      taps.push_back({s.l, s.weight, l0, l0 < top ? lod - l0 : 0.0});
    }
    chain.push_back(ForEachTexel(LevelSize(o.size, k), [&](const Vec3& n) {
      Vec3 t, b;
      OrthonormalFrame(n, t, b);
      Vec3 sum{0, 0, 0};
      double weight = 0.0;
      for (const Tap& tap : taps) {
        const CubeAddress at = DirectionToCube(tap.local.x * t + tap.local.y * b + tap.local.z * n);  // once for both mips
        const Rgba a = samplers[tap.level].Bilinear(at);
        Vec3 v{a.r, a.g, a.b};
        if (tap.blend > 0.0) {
          const Rgba c = samplers[tap.level + 1].Bilinear(at);
          v += tap.blend * (Vec3{c.r, c.g, c.b} - v);
        }
        sum += tap.weight * v;
        weight += tap.weight;
      }
      return weight > 0.0 ? sum / weight : Vec3{0, 0, 0};
    }));
  }
  samplers.clear();
  chain[0] = std::move(pyramid[0]);
  return chain;
}

}  // namespace

std::vector<EnvMap> PrefilterChain(const EnvMap& source, const PrefilterOptions& o) {
  PROBEBAKE_CHECK(o.size >= 1 && o.samples >= 0 && o.tolerance > 0.0, "prefilter: size, samples and tolerance must be positive");
  const int levels = o.levels > 0 ? o.levels : DefaultLevelCount(o.size);
  ResampleOptions baseQuality;
  if (o.samples == 0 && o.tolerance >= kFastBaseTolerance) baseQuality.quality = ResampleQuality::Fast;
  EnvMap base = Resample(source, Layout::Cube, o.size, o.size, baseQuality);
  if (o.samples > 0) return SampledChain(std::move(base), levels, o);
  std::vector<EnvMap> chain(1);  // level 0 is the base, moved in once nothing reads it
  {
    const CubeTexelTree tree(base);
    for (int k = 1; k < levels; ++k) chain.push_back(tree.Convolve(o.model, GgxAlpha(LevelRoughness(k, levels)), LevelSize(o.size, k), o.tolerance));
  }
  chain[0] = std::move(base);
  return chain;
}

std::vector<EnvMap> PrefilterChainReference(const EnvMap& base, const PrefilterOptions& o, int stride) {
  PROBEBAKE_CHECK(base.layout == Layout::Cube, "prefilter reference: the base must be a cube");
  const int levels = o.levels > 0 ? o.levels : DefaultLevelCount(base.Width());
  struct Texel {
    Vec3 d, lOmega;
    double omega;
  };
  std::vector<Texel> texels;
  const SolidAngleTable omega(Layout::Cube, base.Width(), base.Height());
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < base.Height(); ++j)
      for (int i = 0; i < base.Width(); ++i) {
        const float* t = base.faces[f].Texel(i, j);
        const double w = omega.At(f, i, j);
        texels.push_back({TexelPointToDirection(Layout::Cube, base.Width(), base.Height(), {f, i + 0.5, j + 0.5}), w * Vec3(t[0], t[1], t[2]), w});
      }
  std::vector<EnvMap> chain = {base};
  for (int k = 1; k < levels; ++k) {
    const double alpha = GgxAlpha(LevelRoughness(k, levels));
    const int size = LevelSize(base.Width(), k);
    chain.push_back(ForEachTexel(size, [&](const Vec3& n, int i, int j) {
      if (!OnReferenceGrid(size, stride, i, j)) return Vec3{0, 0, 0};
      Vec3 sum{0, 0, 0};
      double weight = 0.0;
      for (const Texel& t : texels) {
        const double w = LobeWeight(o.model, alpha, n, t.d);
        if (w <= 0.0) continue;
        sum += w * t.lOmega;
        weight += w * t.omega;
      }
      return weight > 0.0 ? sum / weight : Vec3{0, 0, 0};
    }));
  }
  return chain;
}

EnvMap IrradianceCube(const EnvMap& source, int size, IrradianceMethod method) {
  if (method == IrradianceMethod::Sh9) {
    const ShCoeffs e = RadianceToIrradiance(ProjectEnvMap(source, 9));
    return ForEachTexel(size, [&](const Vec3& n) {
      const ShRgb v = EvaluateSh(e, n);
      return Vec3{std::max(0.0, v[0]), std::max(0.0, v[1]), std::max(0.0, v[2])} / kPi;
    });
  }
  struct Texel {
    Vec3 d, lOmega;
  };
  std::vector<Texel> texels;
  const SolidAngleTable omega(source.layout, source.Width(), source.Height());
  for (int f = 0; f < source.FaceCount(); ++f)
    for (int j = 0; j < source.Height(); ++j)
      for (int i = 0; i < source.Width(); ++i) {
        const double w = omega.At(f, i, j);
        if (w <= 0.0) continue;
        const float* t = source.faces[f].Texel(i, j);
        texels.push_back({TexelPointToDirection(source.layout, source.Width(), source.Height(), {f, i + 0.5, j + 0.5}), w * Vec3(t[0], t[1], t[2])});
      }
  return ForEachTexel(size, [&](const Vec3& n) {
    Vec3 e{0, 0, 0};
    for (const Texel& t : texels) {
      const double c = glm::dot(n, t.d);
      if (c > 0.0) e += c * t.lOmega;
    }
    return e / kPi;
  });
}

}  // namespace probebake
