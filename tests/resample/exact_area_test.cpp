// The resampler against an independent exact area average, over the whole corpus.
//
// The reference is computed here from first principles, not with the production code's clipping:
// every output texel is split into convex spherical polygons Q with great-circle edges (a cube
// texel is one; an octahedral texel one per octant it touches), and the overlap of Q with lat-long
// texel (i, j) is integrated meridian by meridian,
//   Ω(Q ∩ T_ij) = ∫_{φ_i}^{φ_i+1} [cos max(θa(φ), θ_j) − cos min(θb(φ), θ_j+1)]⁺ dφ,
// where [θa(φ), θb(φ)] is the arc of the meridian at φ inside Q. Each edge's plane n·d ≥ 0 bounds θ
// along a meridian by θ*(φ) with cos θ* = −sgn(n_y) A / √(A² + n_y²), A = n_x cos φ + n_z sin φ =
// R cos(φ − φ0), whose integral is closed: ∫ cos θ* dφ = −sgn(n_y) asin(R sin(φ − φ0) / √(R² + n_y²)).
// Between the φ where the active edge changes (Q's vertices) or θ* crosses a row boundary, the
// integrand is one such term or a constant, so the reference is exact up to rounding. It checks
// itself: each input texel's overlaps must add up to its solid angle, each output texel's to its own.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "probebake/resample/resample.h"
#include "test_support.h"

namespace probebake {
namespace {

struct Overlap {
  uint32_t out, in;  // output texel (face · N + y) · N + x; input texel j · W + i
  double omega;
};

double LatLongTheta(int row, int height) { return kPi * row / height; }

// Adds the overlaps of the convex spherical polygon `q` (vertices in order) with every texel of a
// width × height lat-long map.
void OverlapWithLatLong(const std::vector<Vec3>& q, uint32_t outIndex, int width, int height, std::vector<Overlap>& result) {
  const int m = int(q.size());
  Vec3 centroid{0, 0, 0};
  for (const Vec3& v : q) centroid += v;
  struct Edge {
    double r, phi0, b;  // A(φ) = r cos(φ − φ0), b = n_y
  };
  std::vector<Edge> edges;
  bool north = true, south = true;
  for (int k = 0; k < m; ++k) {
    Vec3 n = glm::cross(q[k], q[(k + 1) % m]);
    if (glm::dot(n, centroid) < 0) n = -n;
    n /= glm::length(n);
    edges.push_back({std::hypot(n.x, n.z), std::atan2(n.z, n.x), n.y});
    north &= n.y >= -1e-15;
    south &= n.y <= 1e-15;
  }
  // The arc [θa, θb] of the meridian φ inside Q, and which edges bound it (−1: the pole).
  auto arc = [&](double phi, double& ta, double& tb, int& ka, int& kb) {
    ta = 0.0, tb = kPi, ka = -1, kb = -1;
    for (int k = 0; k < m; ++k) {
      const double a = edges[k].r * std::cos(phi - edges[k].phi0), b = edges[k].b;
      if (std::abs(b) < 1e-15) {
        if (a < 0) tb = -1.0;  // the meridian misses Q
        continue;
      }
      if (b > 0) {
        const double t = std::atan2(b, -a);
        if (t < tb) tb = t, kb = k;
      } else {
        const double t = std::atan2(-b, a);
        if (t > ta) ta = t, ka = k;
      }
    }
  };
  // ∫ cos θ dφ over [p0, p1] for the bound of edge k, or for a constant θ.
  auto integralCos = [&](int k, double theta, double p0, double p1) {
    if (k < 0) return std::cos(theta) * (p1 - p0);
    const Edge& e = edges[k];
    const double c = e.r / std::hypot(e.r, e.b), s = e.b > 0 ? -1.0 : 1.0;
    return s * (std::asin(c * std::sin(p1 - e.phi0)) - std::asin(c * std::sin(p0 - e.phi0)));
  };
  // Longitude range: all of it around a pole, else the vertices' (unwrapped), which bound it
  // because great-circle arcs are monotonic in φ.
  double lo = -kPi, hi = kPi;
  std::vector<double> vertexPhi;
  if (!north && !south) {
    double ref = 0;
    bool first = true;
    for (const Vec3& v : q) {
      if (std::hypot(v.x, v.z) < 1e-12) continue;
      double p = std::atan2(v.z, v.x);
      if (first) ref = p, lo = hi = p, first = false;
      p += kTwoPi * std::round((ref - p) / kTwoPi);
      lo = std::min(lo, p);
      hi = std::max(hi, p);
      vertexPhi.push_back(p);
    }
  } else {
    for (const Vec3& v : q)
      if (std::hypot(v.x, v.z) >= 1e-12) vertexPhi.push_back(std::atan2(v.z, v.x));
  }
  // Rows: from the polygon's θ extent, sampled along its edges, one row of margin.
  double tmin = kPi, tmax = 0;
  for (int k = 0; k < m; ++k)
    for (int s = 0; s <= 32; ++s) {
      const Vec3 v = glm::normalize(q[k] + (s / 32.0) * (q[(k + 1) % m] - q[k]));
      const double t = std::acos(std::clamp(v.y, -1.0, 1.0));
      tmin = std::min(tmin, t);
      tmax = std::max(tmax, t);
    }
  if (north) tmin = 0;
  if (south) tmax = kPi;
  const int j0 = std::max(0, int(std::floor(tmin / kPi * height)) - 1);
  const int j1 = std::min(height - 1, int(std::floor(tmax / kPi * height)) + 1);
  const double dphi = kTwoPi / width;
  const int i0 = int(std::floor((lo + kPi) / dphi)), i1 = int(std::ceil((hi + kPi) / dphi)) - 1;
  std::vector<double> cuts;
  for (int ci = i0; ci <= std::max(i0, i1); ++ci) {
    const double c0 = std::max(lo, -kPi + ci * dphi), c1 = std::min(hi, -kPi + (ci + 1) * dphi);
    if (c1 <= c0) continue;
    const int column = ((ci % width) + width) % width;
    for (int j = j0; j <= j1; ++j) {
      const double theta0 = LatLongTheta(j, height), theta1 = LatLongTheta(j + 1, height);
      cuts.assign({c0, c1});
      auto addCut = [&](double p) {
        for (int w = -2; w <= 2; ++w) {
          const double x = p + w * kTwoPi;
          if (x > c0 && x < c1) cuts.push_back(x);
        }
      };
      for (double p : vertexPhi) addCut(p);
      for (const Edge& e : edges) {
        if (std::abs(e.b) < 1e-15) {
          addCut(e.phi0 + 0.5 * kPi);
          addCut(e.phi0 - 0.5 * kPi);
          continue;
        }
        for (double theta : {theta0, theta1}) {
          if (theta <= 0 || theta >= kPi) continue;
          const double x = -e.b * std::cos(theta) / std::sin(theta) / e.r;
          if (std::abs(x) > 1) continue;
          addCut(e.phi0 + std::acos(x));
          addCut(e.phi0 - std::acos(x));
        }
      }
      std::sort(cuts.begin(), cuts.end());
      double omega = 0;
      for (size_t c = 0; c + 1 < cuts.size(); ++c) {
        const double p0 = cuts[c], p1 = cuts[c + 1];
        if (p1 - p0 <= 0) continue;
        double ta, tb;
        int ka, kb;
        arc(0.5 * (p0 + p1), ta, tb, ka, kb);
        const double a = std::max(ta, theta0), b = std::min(tb, theta1);
        if (b <= a) continue;
        omega += integralCos(ta > theta0 ? ka : -1, theta0, p0, p1) - integralCos(tb < theta1 ? kb : -1, theta1, p0, p1);
      }
      if (omega > 0) result.push_back({outIndex, uint32_t(j * width + column), omega});
    }
  }
}

// The octahedral decode of CONVENTIONS.md, written out again here.
Vec3 OctDecode(double px, double py) {
  Vec3 v{px, py, 1.0 - std::abs(px) - std::abs(py)};
  if (v.z < 0) {
    const double x = v.x;
    v.x = (1.0 - std::abs(v.y)) * (x >= 0 ? 1.0 : -1.0);
    v.y = (1.0 - std::abs(x)) * (v.y >= 0 ? 1.0 : -1.0);
  }
  return glm::normalize(v);
}

// Keeps the part of a convex polygon with n·p ≤ c.
std::vector<Vec2> ClipConvex(const std::vector<Vec2>& poly, const Vec2& n, double c) {
  std::vector<Vec2> out;
  for (size_t k = 0; k < poly.size(); ++k) {
    const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    const double da = glm::dot(n, a) - c, db = glm::dot(n, b) - c;
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

// The spherical polygons of each output texel.
std::vector<std::pair<uint32_t, std::vector<Vec3>>> OutputPolygons(Layout layout, int n) {
  std::vector<std::pair<uint32_t, std::vector<Vec3>>> polys;
  for (int f = 0; f < (layout == Layout::Cube ? 6 : 1); ++f)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const uint32_t index = uint32_t((f * n + y) * n + x);
        if (layout == Layout::Cube) {
          // Corners from the face table of CONVENTIONS.md (sc = 2s − 1, tc = 2t − 1).
          std::vector<Vec3> q;
          for (auto [s, t] : {std::pair{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}}) {
            const double sc = 2.0 * s / n - 1.0, tc = 2.0 * t / n - 1.0;
            const Vec3 table[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc}, {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
            q.push_back(glm::normalize(table[f]));
          }
          polys.push_back({index, q});
          continue;
        }
        const double x0 = 2.0 * x / n - 1, x1 = 2.0 * (x + 1) / n - 1, y0 = 2.0 * y / n - 1, y1 = 2.0 * (y + 1) / n - 1;
        for (double sx : {-1.0, 1.0})
          for (double sy : {-1.0, 1.0})
            for (double side : {1.0, -1.0}) {
              std::vector<Vec2> p = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
              p = ClipConvex(p, {-sx, 0}, 0);
              p = ClipConvex(p, {0, -sy}, 0);
              p = ClipConvex(p, side * Vec2{sx, sy}, side);
              if (p.size() < 3) continue;
              double area = 0;
              for (size_t k = 0; k < p.size(); ++k) area += p[k].x * p[(k + 1) % p.size()].y - p[(k + 1) % p.size()].x * p[k].y;
              if (std::abs(area) < 1e-14) continue;
              std::vector<Vec3> q;
              q.reserve(p.size());
              for (const Vec2& v : p) q.push_back(OctDecode(v.x, v.y));
              polys.push_back({index, q});
            }
      }
  return polys;
}

std::vector<Overlap> ReferenceOverlaps(int width, int height, Layout layout, int n) {
  const auto polygons = OutputPolygons(layout, n);
  std::vector<std::vector<Overlap>> each(polygons.size());
  tbb::parallel_for(size_t(0), polygons.size(), [&](size_t k) { OverlapWithLatLong(polygons[k].second, polygons[k].first, width, height, each[k]); });
  std::vector<Overlap> result;
  for (const auto& e : each) result.insert(result.end(), e.begin(), e.end());
  return result;
}

struct Case {
  Layout layout;
  int size;
};

TEST(ResampleExactArea, MatchesTheIndependentAreaAverageOnTheWholeCorpus) {
  const Case cases[] = {{Layout::Cube, 32}, {Layout::Cube, 64}, {Layout::Octahedral, 64}};
  struct Reference {
    int width, height;
    Case c;
    std::vector<Overlap> overlaps;
  };
  std::vector<Reference> references;
  auto reference = [&](int w, int h, const Case& c) -> const std::vector<Overlap>& {
    for (const Reference& r : references)
      if (r.width == w && r.height == h && r.c.layout == c.layout && r.c.size == c.size) return r.overlaps;
    references.push_back({w, h, c, ReferenceOverlaps(w, h, c.layout, c.size)});
    const std::vector<Overlap>& o = references.back().overlaps;
    // The reference checks itself against the exact texel solid angles on both sides.
    std::vector<double> in(size_t(w) * h, 0.0), out(size_t(c.size) * c.size * (c.layout == Layout::Cube ? 6 : 1), 0.0);
    for (const Overlap& x : o) in[x.in] += x.omega, out[x.out] += x.omega;
    double worstIn = 0, worstOut = 0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double exact = TexelSolidAngle(Layout::LatLong, w, h, 0, i, j);
        worstIn = std::max(worstIn, std::abs(in[size_t(j) * w + i] / exact - 1));
      }
    for (size_t t = 0; t < out.size(); ++t) {
      const int f = int(t / (size_t(c.size) * c.size)), y = int(t / c.size % c.size), x = int(t % c.size);
      worstOut = std::max(worstOut, std::abs(out[t] / TexelSolidAngle(c.layout, c.size, c.size, f, x, y) - 1));
    }
    std::printf("[figure] reference %dx%d -> %s %d: %zu overlaps, worst texel sum %.1e (input) %.1e (output)\n", w, h, LayoutName(c.layout), c.size,
                o.size(), worstIn, worstOut);
    EXPECT_LT(worstIn, 1e-9);
    EXPECT_LT(worstOut, 1e-9);
    return o;
  };

  std::vector<double> rmsAll, driftAll;
  for (const testing::CorpusMap& m : testing::CorpusMaps()) {
    const EnvMap map = testing::ReadCorpusMap(m);
    const ChannelIntegral e0 = IntegrateSphere(map);
    for (const Case& c : cases) {
      const std::vector<Overlap>& overlaps = reference(map.Width(), map.Height(), c);
      const EnvMap ours = Resample(map, c.layout, c.size, c.size);
      std::vector<double> ref(size_t(c.size) * c.size * ours.FaceCount() * 3, 0.0);
      for (const Overlap& o : overlaps) {
        const float* t = map.faces[0].Data() + size_t(o.in) * 4;
        for (int ch = 0; ch < 3; ++ch) ref[size_t(o.out) * 3 + ch] += o.omega * t[ch];
      }
      double num = 0, den = 0;
      for (int f = 0; f < ours.FaceCount(); ++f)
        for (int y = 0; y < c.size; ++y)
          for (int x = 0; x < c.size; ++x) {
            const double omega = TexelSolidAngle(c.layout, c.size, c.size, f, x, y);
            const size_t t = (size_t(f) * c.size + y) * c.size + x;
            for (int ch = 0; ch < 3; ++ch) {
              const double r = ref[3 * t + ch] / omega, v = ours.faces[size_t(f)].Texel(x, y)[ch];
              num += omega * (v - r) * (v - r);
              den += omega * r * r;
            }
          }
      const double rms = std::sqrt(num / den);
      const ChannelIntegral e1 = IntegrateSphere(ours);
      double drift = 0;
      for (int ch = 0; ch < 3; ++ch) drift = std::max(drift, std::abs(e1.rgb[ch] / e0.rgb[ch] - 1));
      std::printf("[figure] %s %dx%d -> %s %d: relative RMS vs exact area average %.2e, energy drift %.2e\n", m.name.c_str(), map.Width(),
                  map.Height(), LayoutName(c.layout), c.size, rms, drift);
      EXPECT_LT(rms, 1e-5) << m.name << " -> " << LayoutName(c.layout) << " " << c.size;
      EXPECT_LT(drift, 1e-5) << m.name << " -> " << LayoutName(c.layout) << " " << c.size;
      rmsAll.push_back(rms);
      driftAll.push_back(drift);
    }
  }
  auto medianAndMax = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return std::pair{v[v.size() / 2], v.back()};
  };
  const auto [rmsMedian, rmsMax] = medianAndMax(rmsAll);
  const auto [driftMedian, driftMax] = medianAndMax(driftAll);
  std::printf("[figure] corpus, %zu conversions: relative RMS vs exact area average median %.1e worst %.1e; energy drift median %.1e worst %.1e\n",
              rmsAll.size(), rmsMedian, rmsMax, driftMedian, driftMax);
}

}  // namespace
}  // namespace probebake
