#include "probebake/resample/resample.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "probebake/core/fast_atan.h"
#include "probebake/resample/conservative_remap.h"
#include "probebake/resample/latlong_over_cube.h"
#include "probebake/resample/latlong_over_latlong.h"
#include "probebake/resample/polar_longitude_levels_detail.h"
#include "probebake/sphere/cube.h"
#include "probebake/sphere/latlong.h"
#include "probebake/sphere/sampler_detail.h"
#include "probebake/sphere/texel_loop.h"

namespace probebake {

namespace {

// Where an output texel's centre looks into the source: for a disc output texel outside the disc,
// the point just inside the rim on its radius.
TexelPoint SamplingCentre(Layout layout, int width, int height, int face, int i, int j) {
  TexelPoint centre{face, i + 0.5, j + 0.5};
  if (!TexelInDomain(layout, width, height, i, j)) {
    Vec2 ab{2.0 * centre.x / width - 1.0, 1.0 - 2.0 * centre.y / height};
    ab *= (1.0 - 1.0 / width) / glm::length(ab);
    centre.x = 0.5 * (ab.x + 1.0) * width;
    centre.y = 0.5 * (1.0 - ab.y) * height;
  }
  return centre;
}

// Output texel index: (face · height + y) · width + x (as conservative_remap.h's sums).
size_t OutputIndex(int width, int height, int face, int i, int j) { return (size_t(face) * height + j) * width + i; }

// The local ratio of texel sizes, output over input, from the Jacobians at one direction d (that of
// an output texel's sampling centre, whose Jacobian is jacobianOut): a partial texel at a disc's rim
// is no finer than its neighbours. (A lat-long's, (2π/W)(π/H) sin θ, without its texel coordinates:
// the commonest source, and a third of the plan's time otherwise.)
double TexelSizeRatio(const EnvMap& source, double jacobianOut, const Vec3& d) {
  const int sw = source.Width(), sh = source.Height();
  const double jacobianIn = source.layout == Layout::LatLong ? (kTwoPi / sw) * (kPi / sh) * std::sqrt(d.x * d.x + d.z * d.z) / glm::length(d)
                                                             : TexelJacobian(source.layout, sw, sh, DirectionToTexelPoint(source.layout, sw, sh, d));
  return jacobianIn > 0.0 ? jacobianOut / jacobianIn : std::numeric_limits<double>::infinity();
}

// Per output texel: its size over that of the source texels under its centre, and so whether it
// needs the exact footprint mean (resample/conservative_remap.h's OutputNeed).
struct OutputPlan {
  std::vector<double, LargeBufferAllocator<double>> ratio;
  std::vector<OutputNeed> need;
  bool AnyExact() const { return std::find(need.begin(), need.end(), OutputNeed::Exact) != need.end(); }
};

OutputPlan PlanOutput(const EnvMap& source, Layout layout, int width, int height, int faces, const SolidAngleTable& outOmega, double exactAbove) {
  const bool disc = IsDiscLayout(layout);
  OutputPlan plan;
  plan.ratio.resize(size_t(faces) * height * width);
  plan.need.resize(plan.ratio.size());
  ForEachTexel(faces, width, height, [&](int face, int i, int j) {
    const TexelPoint centre = SamplingCentre(layout, width, height, face, i, j);
    const Vec3 d = TexelPointToDirection(layout, width, height, centre);
    const double jacobianOut = TexelJacobian(layout, width, height, centre);
    const double omegaOut = outOmega.At(face, i, j);
    const double rho = TexelSizeRatio(source, jacobianOut, d);
    const size_t o = OutputIndex(width, height, face, i, j);
    plan.ratio[o] = rho;
    // Input texels centred on a texel far finer than the threshold (4× below it) overlap no
    // texel that needs the exact mean: the remap skips them.
    // A disc texel with (almost) none of its area on the disc has no footprint to average.
    const bool footprint = omegaOut > 1e-6 * jacobianOut;
    // (Not at a disc's rim, where the ratio changes within a texel.)
    plan.need[o] = footprint && rho >= exactAbove                    ? OutputNeed::Exact
                   : (footprint && rho >= 0.25 * exactAbove) || disc ? OutputNeed::Near
                                                                     : OutputNeed::Far;
  });
  return plan;
}

// How the exact means are found. Lat-long to cube, the common job, by contour integrals, and
// lat-long to lat-long, separable: exact, and far faster than cutting every input texel; they fill
// every texel of the output (the magnified ones are overwritten afterwards). Any other pair by
// conservative remapping, into sums per output texel.
enum class ExactPath { LatLongOverCube, LatLongOverLatLong, ConservativeRemap };

ExactPath ChooseExactPath(Layout from, Layout to, int width, int height) {
  if (from == Layout::LatLong && to == Layout::Cube && width == height) return ExactPath::LatLongOverCube;
  if (from == Layout::LatLong && to == Layout::LatLong) return ExactPath::LatLongOverLatLong;
  return ExactPath::ConservativeRemap;
}

// The solid-angle-weighted mean of k × k bilinear taps over output texel (face, i, j), or of one at
// its sampling centre for k = 1 (or where every node lies beyond a disc's rim).
void BilinearTapMean(const EnvSampler& sampler, Layout layout, int width, int height, int face, int i, int j, int k, float* texel) {
  double sum[3] = {0, 0, 0}, weight = 0.0;
  if (k > 1) {
    for (int b = 0; b < k; ++b)
      for (int a = 0; a < k; ++a) {
        const TexelPoint node{face, i + (a + 0.5) / k, j + (b + 0.5) / k};
        const double w = TexelJacobian(layout, width, height, node);
        if (w <= 0.0) continue;  // a disc node beyond the rim
        const Rgba v = sampler.Bilinear(TexelPointToDirection(layout, width, height, node));
        sum[0] += w * v.r;
        sum[1] += w * v.g;
        sum[2] += w * v.b;
        weight += w;
      }
  }
  if (weight <= 0.0) {
    const Rgba v = sampler.Bilinear(TexelPointToDirection(layout, width, height, SamplingCentre(layout, width, height, face, i, j)));
    sum[0] = v.r;
    sum[1] = v.g;
    sum[2] = v.b;
    weight = 1.0;
  }
  for (int c = 0; c < 3; ++c) texel[c] = float(sum[c] / weight);
}

// ResampleQuality::Fast: taps only, k = round(√ρ) a side (about one input texel apart), no plan and
// no exact path. (Rounding rather than ceil(√ρ): one tap where the output texel is up to 2.25× the
// input's, as at the default size, at the same error on the frontier's maps and a quarter of the taps.
// k is not held to a few: the taps of a whole map stay about as many as its input texels, and a
// strong reduction with a one-texel sun needs every one of them.)
// The taps' size ratio as a side count: k = round(√ρ), at least 1, at most 64 (ρ may be ∞). Written
// out: std::lround and std::fmin are library calls on the x86-64 baseline, made once per texel.
int TapsPerSide(double rho) {
  const double side = std::sqrt(rho), capped = side < 64.0 ? side : 64.0;  // as fmin: ∞ (and NaN) give 64
  const int down = int(capped);
  return std::max(1, capped - down >= 0.5 ? down + 1 : down);  // lround of a number ≥ 0: halves away from 0
}

// BilinearTapMean of cube texel (face, i, j) over a lat-long source for k > 1, read from one level
// of PolarLongitudeLevels (level 0: the map), the node loop with the layouts' lookups written out
// (the same nodes, weights and arithmetic: the same bits; a cube node's weight is never 0).
// On a side face a node's longitude and horizontal length depend on its column alone: found once
// per column of nodes (k, not k², arctangents and square roots; the same values).
void CubeTapMeanOverLatLong(const PolarLongitudeLevels& levels, int level, int n, int face, int i, int j, int k, float* texel) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi, kOneOverPi = 1.0 / kPi;  // DirectionToLatLong's
  double sum[3] = {0, 0, 0}, weight = 0.0;
  if (CubeFace(face) != CubeFace::PosY && CubeFace(face) != CubeFace::NegY) {
    double u[64], horizontal[64];  // k ≤ 64 (TapsPerSide)
    for (int a = 0; a < k; ++a) {
      const Vec3 d = CubeToDirection(CubeFace(face), (i + (a + 0.5) / k) / n, 0.5);  // x and z depend on the column only
      u[a] = 0.5 + FastAtan2(d.z, d.x) * kInvTwoPi;
      horizontal[a] = std::sqrt(d.x * d.x + d.z * d.z);
    }
    for (int b = 0; b < k; ++b) {
      const double y = j + (b + 0.5) / k;
      const double dy = -(2.0 * (y / n) - 1.0);  // CubeToDirection's y on a side face
      for (int a = 0; a < k; ++a) {
        const double w = CubeJacobian(n, i + (a + 0.5) / k, y);
        alignas(16) float t[4];
        _mm_store_ps(t, levels.Bilinear(level, u[a], FastAtan2(horizontal[a], dy) * kOneOverPi));
        sum[0] += w * t[0];
        sum[1] += w * t[1];
        sum[2] += w * t[2];
        weight += w;
      }
    }
    for (int c = 0; c < 3; ++c) texel[c] = float(sum[c] / weight);
    return;
  }
  for (int b = 0; b < k; ++b) {
    const double y = j + (b + 0.5) / k;
    for (int a = 0; a < k; ++a) {
      const double x = i + (a + 0.5) / k;
      const double w = CubeJacobian(n, x, y);
      const Vec3 d = CubeToDirection(CubeFace(face), x / n, y / n);
      const double u = 0.5 + FastAtan2(d.z, d.x) * kInvTwoPi;
      const double v = FastAtan2(std::sqrt(d.x * d.x + d.z * d.z), d.y) * kOneOverPi;
      alignas(16) float t[4];
      _mm_store_ps(t, levels.Bilinear(level, u, v));
      sum[0] += w * t[0];
      sum[1] += w * t[1];
      sum[2] += w * t[2];
      weight += w;
    }
  }
  for (int c = 0; c < 3; ++c) texel[c] = float(sum[c] / weight);
}

// ResampleByTaps from a lat-long to a cube, the default conversion: k × k bilinear taps a texel,
// k = round(√ρ) against the texels of the level it reads (PolarLongitudeLevels: the map itself but
// within ~15° of the poles), without the general loop's per-texel layout dispatch, and
// with what depends on a side face's column alone (the longitude, the horizontal length of the
// direction) found once per column, not per texel: a side face's texel then takes one arctangent,
// not two.
void LatLongToCubeByTaps(const EnvSampler& sampler, EnvMap& out) {
  const EnvMap& source = sampler.Map();
  const int n = out.Width(), sw = source.Width(), sh = source.Height();
  constexpr double kInvTwoPi = 1.0 / kTwoPi, kOneOverPi = 1.0 / kPi;  // DirectionToLatLong's
  const double texelIn = (kTwoPi / sw) * (kPi / sh);                  // TexelSizeRatio's
  const PolarLongitudeLevels levels(sampler, n);
  struct Column {
    double u, horizontal;  // lat-long u; √(x² + z²) of the direction
  };
  std::vector<std::vector<Column>> columns(kCubeFaceCount);
  for (int face = 0; face < kCubeFaceCount; ++face) {
    if (CubeFace(face) == CubeFace::PosY || CubeFace(face) == CubeFace::NegY) continue;
    for (int i = 0; i < n; ++i) {
      const Vec3 d = CubeToDirection(CubeFace(face), (i + 0.5) / n, 0.5);  // x and z depend on the column only
      columns[size_t(face)].push_back({0.5 + FastAtan2(d.z, d.x) * kInvTwoPi, std::sqrt(d.x * d.x + d.z * d.z)});
    }
  }
  // Side faces where no texel needs more than one tap nor reads a level, as at the default size:
  // ρ ≤ (2/n)² / texelIn there (the cube texel's solid angle is at most (2/n)² / (1 + s² + t²)^1.5,
  // the lat-long's at least texelIn · 1 / √(1 + s² + t²)), and sin θ ≥ 1/√2. Their texels then
  // take one arctangent and one lookup, the same bits as the loop below.
  const bool sidesOneTap = (2.0 / n) * (2.0 / n) / texelIn < 2.2 && levels.MaxSinThetaReadingLevels() < 0.7;
  ForEachMapRow(kCubeFaceCount, n, [&](int face, int j) {
    const std::vector<Column>& column = columns[size_t(face)];
    if (sidesOneTap && !column.empty()) {
      const double dy = -(2.0 * ((j + 0.5) / n) - 1.0);  // CubeToDirection's y on a side face
      for (int i = 0; i < n; ++i) {
        float* texel = out.faces[size_t(face)].Texel(i, j);
        const double v = FastAtan2(column[size_t(i)].horizontal, dy) * kOneOverPi;
        alignas(16) float t[4];
        _mm_store_ps(t, sampler.BilinearRgbaInlined(TexelPoint{0, column[size_t(i)].u * sw, v * sh}));
        texel[0] = t[0], texel[1] = t[1], texel[2] = t[2], texel[3] = 1.0f;
      }
      return;
    }
    for (int i = 0; i < n; ++i) {
      float* texel = out.faces[size_t(face)].Texel(i, j);
      texel[3] = 1.0f;
      const double x = i + 0.5, y = j + 0.5;
      const Vec3 d = CubeToDirection(CubeFace(face), x / n, y / n);
      const double horizontal = column.empty() ? std::sqrt(d.x * d.x + d.z * d.z) : column[size_t(i)].horizontal;
      const double length = glm::length(d), jacobianOut = CubeJacobian(n, x, y);
      const int level = levels.LevelFor(horizontal / length, jacobianOut);
      const double jacobianIn = texelIn * double(1 << level) * horizontal / length;  // level 0: TexelSizeRatio's
      const double rho = jacobianIn > 0.0 ? jacobianOut / jacobianIn : std::numeric_limits<double>::infinity();
      if (const int k = rho < 2.25 ? 1 : TapsPerSide(rho); k > 1) {  // √ρ < 1.5 rounds to 1: no square root
        CubeTapMeanOverLatLong(levels, level, n, face, i, j, k, texel);
        continue;
      }
      const double u = column.empty() ? 0.5 + FastAtan2(d.z, d.x) * kInvTwoPi : column[size_t(i)].u;
      const double v = FastAtan2(horizontal, d.y) * kOneOverPi;
      alignas(16) float t[4];
      _mm_store_ps(t, levels.Bilinear(level, u, v));
      texel[0] = t[0], texel[1] = t[1], texel[2] = t[2];
    }
  });
}

// ResampleByTaps from a cube to a lat-long: the same taps and arithmetic as the general loop (the
// same bits), with each column's cos φ, sin φ and each row's sin θ, cos θ found once, not per texel.
void CubeToLatLongByTaps(const EnvSampler& sampler, EnvMap& out) {
  const int w = out.Width(), h = out.Height(), n = sampler.Map().Width();
  std::vector<double> cosPhi(static_cast<size_t>(w)), sinPhi(static_cast<size_t>(w));
  for (int i = 0; i < w; ++i) {
    const double phi = kTwoPi * ((i + 0.5) / w - 0.5);  // LatLongToDirection's
    cosPhi[size_t(i)] = std::cos(phi);
    sinPhi[size_t(i)] = std::sin(phi);
  }
  ForEachMapRow(1, h, [&](int, int j) {
    const double y = j + 0.5;
    const double theta = kPi * (y / h), s = std::sin(theta), c = std::cos(theta);
    const double jacobianOut = LatLongJacobian(w, h, y);
    for (int i = 0; i < w; ++i) {
      float* texel = out.faces[0].Texel(i, j);
      texel[3] = 1.0f;
      const Vec3 d{cosPhi[size_t(i)] * s, c, sinPhi[size_t(i)] * s};
      const CubeAddress a = DirectionToCube(d);
      const TexelPoint p{int(a.face), a.s * n, a.t * n};
      const double jacobianIn = CubeJacobian(n, p.x, p.y);
      const double rho = jacobianIn > 0.0 ? jacobianOut / jacobianIn : std::numeric_limits<double>::infinity();
      if (const int k = rho < 2.25 ? 1 : TapsPerSide(rho); k > 1) {  // √ρ < 1.5 rounds to 1: no square root
        BilinearTapMean(sampler, Layout::LatLong, w, h, 0, i, j, k, texel);
        continue;
      }
      alignas(16) float t[4];
      _mm_store_ps(t, sampler.BilinearRgbaInlined(p));
      texel[0] = t[0], texel[1] = t[1], texel[2] = t[2];
    }
  });
}

EnvMap ResampleByTaps(const EnvMap& source, Layout layout, int width, int height) {
  EnvMap out = MakeEnvMap(layout, width, height);
  const bool disc = IsDiscLayout(layout);
  const EnvSampler sampler(source);
  if (source.layout == Layout::LatLong && layout == Layout::Cube && width == height) {
    LatLongToCubeByTaps(sampler, out);
    return out;
  }
  if (source.layout == Layout::Cube && layout == Layout::LatLong) {
    CubeToLatLongByTaps(sampler, out);
    return out;
  }
  ForEachTexel(out.FaceCount(), width, height, [&](int face, int i, int j) {
    float* texel = out.faces[size_t(face)].Texel(i, j);
    const bool inside = TexelInDomain(layout, width, height, i, j);
    texel[3] = (disc && !inside) ? 0.0f : 1.0f;
    const TexelPoint centre = SamplingCentre(layout, width, height, face, i, j);
    const Vec3 d = TexelPointToDirection(layout, width, height, centre);
    const double rho = TexelSizeRatio(source, TexelJacobian(layout, width, height, centre), d);
    const int k = inside ? TapsPerSide(rho) : 1;
    if (k > 1) return BilinearTapMean(sampler, layout, width, height, face, i, j, k, texel);
    const Rgba v = sampler.Bilinear(d);
    texel[0] = v.r, texel[1] = v.g, texel[2] = v.b;
  });
  return out;
}

}  // namespace

EnvMap Resample(const EnvMap& source, Layout layout, int width, int height, const ResampleOptions& options) {
  if (options.quality == ResampleQuality::Fast) return ResampleByTaps(source, layout, width, height);
  EnvMap out = MakeEnvMap(layout, width, height);
  const SolidAngleTable outOmega(layout, width, height);
  const OutputPlan plan = PlanOutput(source, layout, width, height, out.FaceCount(), outOmega, options.exactAbove);

  const ExactPath path = ChooseExactPath(source.layout, layout, width, height);
  RemapSums exact;
  if (plan.AnyExact()) {
    switch (path) {
      case ExactPath::LatLongOverCube: LatLongOverCube(source, out); break;
      case ExactPath::LatLongOverLatLong: LatLongOverLatLong(source, out); break;
      case ExactPath::ConservativeRemap: exact = ConservativeRemap(source, layout, width, height, plan.need, options.edgeTolerance); break;
    }
  }

  // The texels the exact path left: the remap's sums over their solid angles, or magnified.
  const bool filled = path != ExactPath::ConservativeRemap;
  const bool disc = IsDiscLayout(layout);
  const EnvSampler sampler(source);
  ForEachTexel(out.FaceCount(), width, height, [&](int face, int i, int j) {
    const size_t o = OutputIndex(width, height, face, i, j);
    if (filled && plan.need[o] == OutputNeed::Exact) return;
    float* texel = out.faces[size_t(face)].Texel(i, j);
    const bool inside = TexelInDomain(layout, width, height, i, j);
    texel[3] = (disc && !inside) ? 0.0f : 1.0f;
    const double omegaOut = outOmega.At(face, i, j);
    // The exact mean, unless some of the footprint went uncovered (it never should: a guard).
    if (plan.need[o] == OutputNeed::Exact && exact.weight[o] > 0.5 * omegaOut) {
      for (int c = 0; c < 3; ++c) texel[c] = float(exact.sum[3 * o + c] / omegaOut);
      return;
    }
    // Magnified: k × k taps, k = ceil(2.5 √ρ) (so at most 0.4 input texels apart).
    const int k = inside ? std::clamp(int(std::ceil(2.5 * std::sqrt(plan.ratio[o]))), 1, 4) : 1;
    BilinearTapMean(sampler, layout, width, height, face, i, j, k, texel);
  });
  return out;
}

ChannelIntegral IntegrateSphere(const EnvMap& map) {
  const SolidAngleTable omega(map.layout, map.Width(), map.Height());
  // Row sums in parallel, then the rows in order: the same bits for any thread count.
  std::vector<std::array<double, 3>> rowSum(size_t(map.FaceCount()) * map.Height(), {0, 0, 0});
  ForEachMapRow(map.FaceCount(), map.Height(), [&](int f, int j) {
    std::array<double, 3> sum{0, 0, 0};
    for (int i = 0; i < map.Width(); ++i) {
      const double w = omega.At(f, i, j);
      const float* t = map.faces[f].Texel(i, j);
      for (int c = 0; c < 3; ++c) sum[c] += w * t[c];
    }
    rowSum[size_t(f) * map.Height() + j] = sum;
  });
  ChannelIntegral total;
  for (const auto& s : rowSum)
    for (int c = 0; c < 3; ++c) total.rgb[c] += s[c];
  return total;
}

}  // namespace probebake
