#include "resample/resample.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <memory>
#include <vector>

#include "sphere/sampler.h"

namespace probebake {


EnvMap Resample(const EnvMap& source, Layout layout, int width, int height, const ResampleOptions& options) {
  // A reduction by more than 64× in texel count is done in halving steps of the source's own
  // layout first, so that the product rule below never needs more than ~20 nodes per axis.
  // Each step is this same footprint integral, so the energy is conserved all the way down (each
  // step adds its own small error, so smaller reductions are done in one step).
  const double outTexels = double(width) * height * (layout == Layout::Cube ? 6 : 1);
  auto texels = [](const EnvMap& m) { return double(m.Width()) * m.Height() * m.FaceCount(); };
  if (options.prereduce && texels(source) > 64.0 * outTexels && source.Width() >= 8 && source.Height() >= 8)
    return Resample(Resample(source, source.layout, source.Width() / 2, source.Height() / 2, options), layout, width, height,
                    options);

  EnvMap out = MakeEnvMap(layout, width, height);
  const EnvSampler sampler(source);
  const SolidAngleTable sourceOmega(source.layout, source.Width(), source.Height());
  const SolidAngleTable outOmega(layout, width, height);
  const int sw = source.Width(), sh = source.Height();
  const bool disc = IsDiscLayout(layout);
  const double nodesPerTexel2 = options.nodesPerInputTexel * options.nodesPerInputTexel;

  // Where a source texel point lies, and whether the map around it is smooth enough to be
  // interpolated between an output texel's corners.
  struct Corner {
    TexelPoint source;
    Vec3 direction;
    double jacobian;
    uint8_t octant;  // signs of the direction, for octahedral sources
  };
  const bool scaleFreeSource = IsScaleFreeLookup(source.layout);  // corners skip the normalisation
  auto corner = [&](int face, double x, double y) {
    Corner c;
    const Vec3 d = scaleFreeSource ? TexelPointToRay(layout, width, height, {face, x, y})
                                   : TexelPointToDirection(layout, width, height, {face, x, y});
    c.source = DirectionToTexelPoint(source.layout, sw, sh, d);
    c.direction = d;
    c.jacobian = TexelJacobian(layout, width, height, {face, x, y});
    c.octant = uint8_t((d.x < 0) | ((d.y < 0) << 1) | ((d.z < 0) << 2));
    return c;
  };
  // The four corners of an output texel can stand for its interior when the source map is one
  // smooth piece across it: one cube face, one octahedral triangle, away from the lat-long seam
  // and poles and the disc rim, and (for disc outputs) wholly inside the disc.
  auto smooth = [&](const Corner* c[4], bool nearOutputRim) {
    double x0 = c[0]->source.x, x1 = x0, y0 = c[0]->source.y, y1 = y0;
    for (int q = 0; q < 4; ++q) {
      if (c[q]->jacobian <= 0.0 || c[q]->source.face != c[0]->source.face) return false;
      x0 = std::min(x0, c[q]->source.x); x1 = std::max(x1, c[q]->source.x);
      y0 = std::min(y0, c[q]->source.y); y1 = std::max(y1, c[q]->source.y);
      // The octahedral map is affine per octant only: a texel across an octant boundary has a kink.
      if ((source.layout == Layout::Octahedral || layout == Layout::Octahedral) && c[q]->octant != c[0]->octant) return false;
      if (IsDiscLayout(source.layout)) {
        const double a = 2.0 * c[q]->source.x / sw - 1.0, b = 2.0 * c[q]->source.y / sh - 1.0;
        if (a * a + b * b > 0.95) return false;
      }
    }
    if (x1 - x0 > 0.25 * sw || y1 - y0 > 0.25 * sh) return false;  // a seam between the corners
    if (nearOutputRim) return false;
    if (source.layout == Layout::LatLong && (y0 < 1.0 || y1 > sh - 1.0)) return false;  // a pole
    return true;
  };

  for (int face = 0; face < out.FaceCount(); ++face) {
    Image& image = out.faces[face];
    // Rows are independent and each texel's result depends only on its own inputs, so the output
    // is bit-identical for any thread count.
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
      std::vector<Corner> top(width + 1), bottom(width + 1);
      for (int i = 0; i <= width; ++i) top[i] = corner(face, i, rows.begin());
      for (int j = rows.begin(); j < rows.end(); ++j) {
        for (int i = 0; i <= width; ++i) bottom[i] = corner(face, i, j + 1);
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
          const Corner* c[4] = {&top[i], &top[i + 1], &bottom[i], &bottom[i + 1]};
          const bool fast = !options.exactNodes && inside &&
                            smooth(c, disc && glm::length(Vec2{2.0 * (i + 0.5) / width - 1.0, 2.0 * (j + 0.5) / height - 1.0}) > 0.95);
          // The texel centre's direction and source point: from the corners where the map is
          // smooth (saves two trigonometric mappings per texel), exactly elsewhere.
          Vec3 d;  // needed by the fast path only if the quadrature fails (see q.weight below)
          TexelPoint sp;
          if (fast) {
            d = c[0]->direction + c[1]->direction + c[2]->direction + c[3]->direction;
            sp = {c[0]->source.face, 0.25 * (c[0]->source.x + c[1]->source.x + c[2]->source.x + c[3]->source.x),
                  0.25 * (c[0]->source.y + c[1]->source.y + c[2]->source.y + c[3]->source.y)};
          } else {
            d = TexelPointToDirection(layout, width, height, centre);
            sp = DirectionToTexelPoint(source.layout, sw, sh, d);
          }
          const int si = std::clamp(int(sp.x), 0, sw - 1), sj = std::clamp(int(sp.y), 0, sh - 1);
          const double omegaOut = outOmega.At(face, i, j);
          const double omegaIn = sourceOmega.At(sp.face, si, sj);
          // k = ceil(nodesPerInputTexel · √ρ) with ρ = Ω_out / Ω_in, found as the least k with
          // k² Ω_in ≥ nodesPerInputTexel² Ω_out: no division and no square root per texel (the two
          // were a tenth of a conversion), and k is small, so the search is short.
          int k = 1;
          if (inside) {
            const double need = nodesPerTexel2 * omegaOut;
            while (k < options.maxNodesPerAxis && double(k) * k * omegaIn < need) ++k;
            if (omegaOut > options.minNodesAbove * omegaIn) k = std::max(k, options.minNodes);
            k = std::min(k, options.maxNodesPerAxis);
          }
          // The k×k product rule over the texel.
          struct Quadrature {
            double sum[3] = {0, 0, 0}, weight = 0;
          };
          // Nodes are convex combinations of the corners' source points: when those are all at
          // least half a texel inside the face, every node's 2×2 taps are, and the lookup needs
          // no clamping or border.
          bool interior = false;
          if (fast) {
            double x0 = c[0]->source.x, x1 = x0, y0 = c[0]->source.y, y1 = y0;
            for (int q = 1; q < 4; ++q) {
              x0 = std::min(x0, c[q]->source.x); x1 = std::max(x1, c[q]->source.x);
              y0 = std::min(y0, c[q]->source.y); y1 = std::max(y1, c[q]->source.y);
            }
            // A millionth of a texel of margin: the nodes' lerps may round past the corners.
            interior = x0 >= 0.5 + 1e-6 && y0 >= 0.5 + 1e-6 && x1 < sw - 0.5 - 1e-6 && y1 < sh - 0.5 - 1e-6;
          }
          auto integrate = [&](int k) {
            Quadrature q;
            const double step = 1.0 / k;  // node spacing in texel fractions (a product, not a division, per node)
            for (int b = 0; b < k; ++b) {
              const double fy = (b + 0.5) * step;
              // Fast path: node positions in the source and their weights interpolated bilinearly
              // from the texel's corners (the map is one smooth piece here, see `smooth`): down
              // the left and right edges once per row of nodes, then across.
              const double lx = c[0]->source.x + fy * (c[2]->source.x - c[0]->source.x);
              const double rx = c[1]->source.x + fy * (c[3]->source.x - c[1]->source.x);
              const double ly = c[0]->source.y + fy * (c[2]->source.y - c[0]->source.y);
              const double ry = c[1]->source.y + fy * (c[3]->source.y - c[1]->source.y);
              const double lj = c[0]->jacobian + fy * (c[2]->jacobian - c[0]->jacobian);
              const double rj = c[1]->jacobian + fy * (c[3]->jacobian - c[1]->jacobian);
              if (fast) {
                // The row of nodes, summed four channels at a time in float (9 to 400 terms of
                // one texel: float's 1e-7 is far below the filter's own error).
                __m128 row = _mm_setzero_ps();
                double rowWeight = 0.0;
                for (int a = 0; a < k; ++a) {
                  const double fx = (a + 0.5) * step;
                  const double w = lj + fx * (rj - lj);
                  const double x = lx + fx * (rx - lx), y = ly + fx * (ry - ly);
                  const __m128 v = interior ? sampler.BilinearRgbaInterior(c[0]->source.face, x, y)
                                            : sampler.BilinearRgba(TexelPoint{c[0]->source.face, x, y});
                  row = _mm_add_ps(row, _mm_mul_ps(_mm_set1_ps(float(w)), v));
                  rowWeight += w;
                }
                alignas(16) float r[4];
                _mm_store_ps(r, row);
                q.sum[0] += r[0]; q.sum[1] += r[1]; q.sum[2] += r[2];
                q.weight += rowWeight;
                continue;
              }
              for (int a = 0; a < k; ++a) {
                // Reference: every node mapped exactly, output pixel → direction → source.
                const double fx = (a + 0.5) * step;
                const TexelPoint node{face, i + fx, j + fy};
                const double w = TexelJacobian(layout, width, height, node);
                if (w <= 0.0) continue;  // a disc node beyond the rim
                const Rgba v = sampler.Bilinear(TexelPointToDirection(layout, width, height, node));
                q.sum[0] += w * v.r; q.sum[1] += w * v.g; q.sum[2] += w * v.b;
                q.weight += w;
              }
            }
            return q;
          };
          Quadrature q;
          if (k == 1) {
            const Rgba v = fast ? sampler.Bilinear(sp) : sampler.Bilinear(d);
            q.sum[0] = v.r; q.sum[1] = v.g; q.sum[2] = v.b;
            q.weight = 1.0;
          } else {
            q = integrate(k);
          }
          if (q.weight <= 0.0) {
            const Rgba v = sampler.Bilinear(d);
            q.sum[0] = v.r; q.sum[1] = v.g; q.sum[2] = v.b;
            q.weight = 1.0;
          }
          const double inverseWeight = 1.0 / q.weight;  // one division, not three
          for (int ch = 0; ch < 3; ++ch) texel[ch] = float(q.sum[ch] * inverseWeight);
          texel[3] = (disc && !inside) ? 0.0f : 1.0f;
        }
        std::swap(top, bottom);
      }
    });
  }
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
