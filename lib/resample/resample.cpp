#include "resample/resample.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "sphere/sampler.h"

namespace probebake {

EnvMap Resample(const EnvMap& source, Layout layout, int width, int height, const ResampleOptions& options) {
  EnvMap out = MakeEnvMap(layout, width, height);
  const EnvSampler sampler(source);
  const SolidAngleTable sourceOmega(source.layout, source.Width(), source.Height());
  const SolidAngleTable outOmega(layout, width, height);
  const int sw = source.Width(), sh = source.Height();
  const bool disc = IsDiscLayout(layout);

  for (int face = 0; face < out.FaceCount(); ++face) {
    Image& image = out.faces[face];
    // Rows are independent and each texel's result depends only on its own inputs, so the output
    // is bit-identical for any thread count.
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
      for (int j = rows.begin(); j < rows.end(); ++j)
        for (int i = 0; i < width; ++i) {
          float* texel = image.Texel(i, j);
          const bool inside = TexelInDomain(layout, width, height, i, j);
          TexelPoint centre{face, i + 0.5, j + 0.5};
          if (!inside) {
            // Outside the disc: give it the colour just inside the rim (so a consumer's bilinear
            // filter does not bleed black) and alpha 0.
            Vec2 ab{2.0 * centre.x / width - 1.0, 1.0 - 2.0 * centre.y / height};
            ab *= (1.0 - 1.0 / width) / glm::length(ab);
            centre.x = 0.5 * (ab.x + 1.0) * width;
            centre.y = 0.5 * (1.0 - ab.y) * height;
          }
          const Vec3 d = TexelPointToDirection(layout, width, height, centre);
          const TexelPoint sp = DirectionToTexelPoint(source.layout, sw, sh, d);
          const int si = std::clamp(int(sp.x), 0, sw - 1), sj = std::clamp(int(sp.y), 0, sh - 1);
          const double ratio = inside ? outOmega.At(face, i, j) / std::max(sourceOmega.At(sp.face, si, sj), 1e-300) : 0.0;
          int k = 1;
          if (ratio > 1.0)
            k = std::clamp(int(std::ceil(options.nodesPerInputTexel * std::sqrt(ratio))), 2, options.maxNodesPerAxis);
          if (k == 1) {
            const Rgba v = sampler.Bilinear(sp);
            texel[0] = v.r; texel[1] = v.g; texel[2] = v.b;
          } else {
            double sum[3] = {0, 0, 0}, weight = 0;
            for (int b = 0; b < k; ++b)
              for (int a = 0; a < k; ++a) {
                const TexelPoint node{face, i + (a + 0.5) / k, j + (b + 0.5) / k};
                const double w = TexelJacobian(layout, width, height, node);
                if (w <= 0.0) continue;  // a disc node beyond the rim
                const Rgba v = sampler.Bilinear(TexelPointToDirection(layout, width, height, node));
                sum[0] += w * v.r; sum[1] += w * v.g; sum[2] += w * v.b;
                weight += w;
              }
            if (weight <= 0.0) {
              const Rgba v = sampler.Bilinear(sp);
              texel[0] = v.r; texel[1] = v.g; texel[2] = v.b;
            } else {
              for (int c = 0; c < 3; ++c) texel[c] = float(sum[c] / weight);
            }
          }
          texel[3] = (disc && !inside) ? 0.0f : 1.0f;
        }
    });
  }
  return out;
}

ChannelIntegral IntegrateSphere(const EnvMap& map) {
  const SolidAngleTable omega(map.layout, map.Width(), map.Height());
  ChannelIntegral total;
  for (int f = 0; f < map.FaceCount(); ++f)
    for (int j = 0; j < map.Height(); ++j)
      for (int i = 0; i < map.Width(); ++i) {
        const double w = omega.At(f, i, j);
        const float* t = map.faces[f].Texel(i, j);
        for (int c = 0; c < 3; ++c) total.rgb[c] += w * t[c];
      }
  return total;
}

}  // namespace probebake
