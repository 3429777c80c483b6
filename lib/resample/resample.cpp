#include "probebake/resample/resample.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include "probebake/resample/conservative_remap.h"
#include "probebake/resample/latlong_over_cube.h"
#include "probebake/resample/latlong_over_latlong.h"
#include "probebake/sphere/sampler_detail.h"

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

}  // namespace

EnvMap Resample(const EnvMap& source, Layout layout, int width, int height, const ResampleOptions& options) {
  EnvMap out = MakeEnvMap(layout, width, height);
  const SolidAngleTable outOmega(layout, width, height);
  const int sw = source.Width(), sh = source.Height();
  const bool disc = IsDiscLayout(layout);
  const int rows = out.FaceCount() * height;
  auto index = [&](int face, int i, int j) { return (size_t(face) * height + j) * width + i; };

  // Per output texel: its size over that of the source texels under its centre.
  std::vector<double, LargeBufferAllocator<double>> ratio(size_t(rows) * width);
  std::vector<OutputNeed> need(ratio.size());
  tbb::parallel_for(0, rows, [&](int r) {
    const int face = r / height, j = r % height;
    for (int i = 0; i < width; ++i) {
      const Vec3 d = TexelPointToDirection(layout, width, height, SamplingCentre(layout, width, height, face, i, j));
      // The local ratio of texel sizes, from the Jacobians at one direction: a partial texel at a
      // disc's rim is no finer than its neighbours. (A lat-long's, (2π/W)(π/H) sin θ, without its
      // texel coordinates: the commonest source, and a third of this loop's time otherwise.)
      const double jacobianIn = source.layout == Layout::LatLong
                                    ? (kTwoPi / sw) * (kPi / sh) * std::sqrt(d.x * d.x + d.z * d.z) / glm::length(d)
                                    : TexelJacobian(source.layout, sw, sh, DirectionToTexelPoint(source.layout, sw, sh, d));
      const double jacobianOut = TexelJacobian(layout, width, height, SamplingCentre(layout, width, height, face, i, j));
      const double omegaOut = outOmega.At(face, i, j);
      const double rho = jacobianIn > 0.0 ? jacobianOut / jacobianIn : std::numeric_limits<double>::infinity();
      const size_t o = index(face, i, j);
      ratio[o] = rho;
      // Input texels centred on a texel far finer than the threshold (4× below it) overlap no
      // texel that needs the exact mean: the remap skips them.
      // A disc texel with (almost) none of its area on the disc has no footprint to average.
      const bool footprint = omegaOut > 1e-6 * jacobianOut;
      // (Not at a disc's rim, where the ratio changes within a texel.)
      need[o] = footprint && rho >= options.exactAbove                 ? OutputNeed::Exact
                : (footprint && rho >= 0.25 * options.exactAbove) || disc ? OutputNeed::Near
                                                                            : OutputNeed::Far;
    }
  });
  RemapSums exact;
  // Lat-long to cube, the common job, by contour integrals, and lat-long to lat-long, separable:
  // exact, and far faster than cutting every input texel. They fill every texel; the magnified ones
  // are overwritten below.
  const bool direct = source.layout == Layout::LatLong && ((layout == Layout::Cube && width == height) || layout == Layout::LatLong);
  if (std::find(need.begin(), need.end(), OutputNeed::Exact) != need.end()) {
    if (direct && layout == Layout::Cube) LatLongOverCube(source, out);
    else if (direct) LatLongOverLatLong(source, out);
    else exact = ConservativeRemap(source, layout, width, height, need, options.edgeTolerance);
  }

  const EnvSampler sampler(source);
  // Rows are independent and each texel's result depends only on its own inputs, so the output
  // is bit-identical for any thread count.
  tbb::parallel_for(0, rows, [&](int r) {
    const int face = r / height, j = r % height;
    Image& image = out.faces[size_t(face)];
    for (int i = 0; i < width; ++i) {
      float* texel = image.Texel(i, j);
      const size_t o = index(face, i, j);
      if (direct && need[o] == OutputNeed::Exact) continue;
      const bool inside = TexelInDomain(layout, width, height, i, j);
      texel[3] = (disc && !inside) ? 0.0f : 1.0f;
      const double omegaOut = outOmega.At(face, i, j);
      // The exact mean, unless some of the footprint went uncovered (it never should: a guard).
      if (need[o] == OutputNeed::Exact && exact.weight[o] > 0.5 * omegaOut) {
        for (int c = 0; c < 3; ++c) texel[c] = float(exact.sum[3 * o + c] / omegaOut);
        continue;
      }
      // Magnified: k × k bilinear taps, k = ceil(2.5 √ρ) (so at most 0.4 input texels apart).
      const int k = inside ? std::clamp(int(std::ceil(2.5 * std::sqrt(ratio[o]))), 1, 4) : 1;
      double sum[3] = {0, 0, 0}, weight = 0.0;
      if (k > 1) {
        for (int b = 0; b < k; ++b)
          for (int a = 0; a < k; ++a) {
            const TexelPoint node{face, i + (a + 0.5) / k, j + (b + 0.5) / k};
            const double w = TexelJacobian(layout, width, height, node);
            if (w <= 0.0) continue;  // a disc node beyond the rim
            const Rgba v = sampler.Bilinear(TexelPointToDirection(layout, width, height, node));
            sum[0] += w * v.r; sum[1] += w * v.g; sum[2] += w * v.b;
            weight += w;
          }
      }
      if (weight <= 0.0) {
        const Rgba v = sampler.Bilinear(TexelPointToDirection(layout, width, height, SamplingCentre(layout, width, height, face, i, j)));
        sum[0] = v.r; sum[1] = v.g; sum[2] = v.b;
        weight = 1.0;
      }
      for (int c = 0; c < 3; ++c) texel[c] = float(sum[c] / weight);
    }
  });
  return out;
}

ChannelIntegral IntegrateSphere(const EnvMap& map) {
  const SolidAngleTable omega(map.layout, map.Width(), map.Height());
  // Row sums in parallel, then the rows in order: the same bits for any thread count.
  const int rows = map.FaceCount() * map.Height();
  std::vector<std::array<double, 3>> rowSum(size_t(rows), {0, 0, 0});
  tbb::parallel_for(0, rows, [&](int r) {
    const int f = r / map.Height(), j = r % map.Height();
    std::array<double, 3> sum{0, 0, 0};
    for (int i = 0; i < map.Width(); ++i) {
      const double w = omega.At(f, i, j);
      const float* t = map.faces[f].Texel(i, j);
      for (int c = 0; c < 3; ++c) sum[c] += w * t[c];
    }
    rowSum[size_t(r)] = sum;
  });
  ChannelIntegral total;
  for (const auto& s : rowSum)
    for (int c = 0; c < 3; ++c) total.rgb[c] += s[c];
  return total;
}

}  // namespace probebake
