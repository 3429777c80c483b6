#include "probebake/resample/conservative_remap.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "probebake/sphere/angular.h"
#include "probebake/sphere/cube.h"
#include "probebake/sphere/disc.h"
#include "probebake/sphere/latlong.h"
#include "probebake/sphere/mirror_ball.h"
#include "probebake/sphere/octahedral.h"

namespace probebake {
namespace {

using Polygon2 = std::vector<Vec2>;
using Polygon3 = std::vector<Vec3>;

constexpr int kMaxChordsPerEdge = 128;
constexpr int kMaxKinks = 8;
// How far from −Z a disc input's rim point is put, in the direction of its azimuth; directions
// closer to −Z than 10× this count as −Z.
constexpr double kRimOffset = 1e-10;  // per input texel edge: an octahedral edge crosses at most 3 folds

// Sutherland–Hodgman against an axis-aligned line: keep p[axis] ≥ c (keepAbove) or ≤ c. The cut
// points are put exactly on the line, so the two sides share them.
void ClipAxis(const Polygon2& in, Polygon2& out, int axis, double c, bool keepAbove) {
  out.clear();
  const size_t n = in.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2& a = in[k];
    const Vec2& b = in[k + 1 == n ? 0 : k + 1];
    const double da = keepAbove ? a[axis] - c : c - a[axis];
    const double db = keepAbove ? b[axis] - c : c - b[axis];
    if (da >= 0.0) out.push_back(a);
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      Vec2 p = a + (da / (da - db)) * (b - a);
      p[axis] = c;
      out.push_back(p);
    }
  }
  if (out.size() < 3) out.clear();
}

// The same against a plane through the origin (a great circle), keeping n·v ≥ 0. The cut point
// lies on the chord between two vertices, which lies in the plane of their great circle: its
// direction is exact.
void ClipPlane(const Polygon3& in, Polygon3& out, const Vec3& n) {
  out.clear();
  const size_t count = in.size();
  for (size_t k = 0; k < count; ++k) {
    const Vec3& a = in[k];
    const Vec3& b = in[k + 1 == count ? 0 : k + 1];
    const double da = glm::dot(n, a), db = glm::dot(n, b);
    if (da >= 0.0) out.push_back(a);
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  if (out.size() < 3) out.clear();
}

// Working buffers of one thread.
struct Scratch {
  Polygon3 outline, clipA, clipB;
  std::vector<Vec2> top, bottom;  // a row's corners in the output chart
  std::vector<int> topChart, bottomChart;
  Polygon2 chart, band, rest, cell, cellRest, tmp;
  std::vector<Vec2> ab;
};

// Calls piece(x, y, polygon) for the part of `poly` (pixel coordinates) in each texel of a
// width × height grid. Rows, and columns unless wrapX, are clamped to the grid (a vertex may
// overshoot its edge by rounding); with wrapX the columns wrap (lat-long).
template <class Piece>
void ClipToGrid(const Polygon2& poly, int width, int height, bool wrapX, Scratch& s, Piece&& piece) {
  double x0 = poly[0].x, x1 = x0, y0 = poly[0].y, y1 = y0;
  for (const Vec2& p : poly) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  auto span = [](double lo, double hi, int n, bool wrap, int& first, int& last) {
    first = int(std::floor(lo));
    last = std::max(first, int(std::ceil(hi)) - 1);
    if (!wrap) {
      first = std::clamp(first, 0, n - 1);
      last = std::clamp(last, 0, n - 1);
    }
  };
  auto column = [&](int c) { return wrapX ? ((c % width) + width) % width : c; };
  int r0, r1, c0, c1;
  span(y0, y1, height, false, r0, r1);
  span(x0, x1, width, wrapX, c0, c1);
  if (r0 == r1 && c0 == c1) {
    piece(column(c0), r0, poly);
    return;
  }
  s.rest = poly;
  for (int r = r0; r <= r1; ++r) {
    if (r < r1) {
      ClipAxis(s.rest, s.band, 1, r + 1.0, false);
      ClipAxis(s.rest, s.tmp, 1, r + 1.0, true);
      std::swap(s.rest, s.tmp);
    } else {
      std::swap(s.band, s.rest);
    }
    if (!s.band.empty()) {
      double bx0 = s.band[0].x, bx1 = bx0;
      for (const Vec2& p : s.band) {
        bx0 = std::min(bx0, p.x);
        bx1 = std::max(bx1, p.x);
      }
      int b0, b1;
      span(bx0, bx1, width, wrapX, b0, b1);
      s.cellRest = s.band;
      for (int c = b0; c <= b1; ++c) {
        if (c < b1) {
          ClipAxis(s.cellRest, s.cell, 0, c + 1.0, false);
          ClipAxis(s.cellRest, s.tmp, 0, c + 1.0, true);
          std::swap(s.cellRest, s.tmp);
        } else {
          std::swap(s.cell, s.cellRest);
        }
        if (!s.cell.empty()) piece(column(c), r, s.cell);
        if (s.cellRest.empty()) break;
      }
    }
    if (s.rest.empty()) break;
  }
}

// A cube face's (sc, tc) of a direction in its pyramid (CONVENTIONS.md, the face table inverted).
Vec2 ProjectToCubeFace(int face, const Vec3& v) {
  switch (CubeFace(face)) {
    case CubeFace::PosX: return {-v.z / v.x, -v.y / v.x};
    case CubeFace::NegX: return {v.z / -v.x, -v.y / -v.x};
    case CubeFace::PosY: return {v.x / v.y, v.z / v.y};
    case CubeFace::NegY: return {v.x / -v.y, -v.z / -v.y};
    case CubeFace::PosZ: return {v.x / v.z, -v.y / v.z};
    case CubeFace::NegZ: return {-v.x / -v.z, -v.y / -v.z};
  }
  return {0, 0};
}

class Remapper {
 public:
  Remapper(const EnvMap& source, Layout layout, int width, int height, const std::vector<OutputNeed>& need, double tolerance)
      : in_(source.layout),
        sw_(source.Width()),
        sh_(source.Height()),
        out_(layout),
        ow_(width),
        oh_(height),
        need_(need),
        tolerance_(tolerance),
        inOmega_(source.layout, sw_, sh_) {
    const bool gnomonicIn = Traits(in_).straightEdges;
    gnomonicOut_ = Traits(out_).straightEdges;
    straight_ = (gnomonicIn && gnomonicOut_) || (in_ == Layout::LatLong && out_ == Layout::LatLong);
    anyFar_ = std::find(need.begin(), need.end(), OutputNeed::Far) != need.end();
    if (in_ == Layout::LatLong) {
      // Corner directions, (cos φ sin θ, cos θ, sin φ sin θ), from per-column and per-row tables.
      for (int i = 0; i <= sw_; ++i) {
        const Vec3 d = TexelPointToDirection(in_, sw_, sh_, {0, double(i), 0.5 * sh_});
        cosPhi_.push_back(d.x);
        sinPhi_.push_back(d.z);
      }
      for (int j = 0; j <= sh_; ++j) {
        const double theta = kPi * j / sh_;
        sinTheta_.push_back(std::sin(theta));
        cosTheta_.push_back(std::cos(theta));
      }
    }
    // The disc layouts' charts curve fast near the rim, where chords are costly and the maps
    // least reliable (CONVENTIONS.md): their edges get 10× the sliver.
    if (IsDiscLayout(in_) || IsDiscLayout(out_)) tolerance_ *= 10.0;
    potential_ = Traits(out_).discPotential;
  }

  struct Piece {
    uint32_t out;
    uint32_t column;  // of the input texel, in the row being cut
    double weight;
  };

  // Cuts row j of input face `face` into pieces. A texel whose corners all lie well inside one
  // output texel (5% of its extent from every edge, so that its edges' curvature cannot reach
  // out) goes there whole without being cut: most texels of a strong reduction.
  void CutRow(int face, int j, Scratch& s, std::vector<Piece>& local, std::vector<Piece>& pieces) const {
    CornerRow(face, j, s.top, s.topChart);
    CornerRow(face, j + 1, s.bottom, s.bottomChart);
    for (int i = 0; i < sw_; ++i) {
      const Vec2* c[4] = {&s.top[i], &s.top[i + 1], &s.bottom[i + 1], &s.bottom[i]};
      const int chart = s.topChart[i];
      bool whole = chart >= 0 && s.topChart[i + 1] == chart && s.bottomChart[i] == chart && s.bottomChart[i + 1] == chart;
      int x = 0, y = 0;
      if (whole) {
        double x0 = c[0]->x, x1 = x0, y0 = c[0]->y, y1 = y0;
        for (const Vec2* p : c) {
          x0 = std::min(x0, p->x);
          x1 = std::max(x1, p->x);
          y0 = std::min(y0, p->y);
          y1 = std::max(y1, p->y);
        }
        const double margin = 0.05 * std::max(x1 - x0, y1 - y0) + 1e-9;
        x = int(std::floor(x0 - margin));
        y = int(std::floor(y0 - margin));
        whole = x == int(std::floor(x1 + margin)) && y == int(std::floor(y1 + margin)) && y >= 0 && y < oh_ &&
                (Traits(out_).wrapsAround || (x >= 0 && x < ow_));
      }
      if (!whole) {
        CutTexel(face, i, j, s, local, pieces);
        continue;
      }
      const double omegaIn = inOmega_.At(face, i, j);
      if (!(omegaIn > 0.0)) continue;
      const int f = Traits(out_).faces > 1 ? chart % 8 : 0;
      const uint32_t o = OutputIndex(f, Traits(out_).wrapsAround ? ((x % ow_) + ow_) % ow_ : x, y);
      if (need_[o] == OutputNeed::Exact) pieces.push_back({o, uint32_t(i), omegaIn});
    }
  }

  // The corners (i, j), i = 0..W, of an input row in the output chart, and their chart (cube
  // face, octant; −1 where a corner is too near a singular place for the fast path above).
  void CornerRow(int face, int j, std::vector<Vec2>& points, std::vector<int>& charts) const {
    points.resize(size_t(sw_) + 1);
    charts.resize(size_t(sw_) + 1);
    for (int i = 0; i <= sw_; ++i) {
      const Vec3 d = CornerDirection(face, i, j);
      int chart = 0;
      Vec2 p;
      switch (out_) {
        case Layout::Cube: {
          const CubeAddress a = DirectionToCube(d);
          chart = int(a.face);
          p = {a.s * ow_, a.t * oh_};
          break;
        }
        case Layout::Octahedral: {
          chart = int(d.x < 0) | (int(d.y < 0) << 1) | (int(d.z < 0) << 2);
          const Vec2 uv = DirectionToOctahedral(d);
          p = {uv.x * ow_, uv.y * oh_};
          break;
        }
        case Layout::LatLong:
          p = PlanarPoint(d, i > 0 ? points[size_t(i) - 1].x : 0.0);
          if (p.y < 0.05 * oh_ || p.y > 0.95 * oh_) chart = -1;  // near a pole, rows curve fast
          break;
        case Layout::MirrorBall:
        case Layout::Angular: {
          const TexelPoint t = DirectionToTexelPoint(out_, ow_, oh_, d);
          p = {t.x, t.y};
          const Vec2 ab = PixelToDisc(ow_, oh_, p.x, p.y);
          if (glm::dot(ab, ab) > 0.9) chart = -1;  // near the rim
          break;
        }
      }
      if (in_ == Layout::Octahedral) {
        // A texel across a fold has a kink: let the exact path split it.
        const double px = 2.0 * i / sw_ - 1.0, py = 2.0 * j / sh_ - 1.0;
        const int fold = int(px < 0) | (int(py < 0) << 1) | (int(std::abs(px) + std::abs(py) > 1.0) << 2);
        chart = chart < 0 ? -1 : chart + 8 * fold;  // the output face or octant stays chart % 8
      }
      if (IsDiscLayout(in_)) {
        const Vec2 ab = PixelToDisc(sw_, sh_, i, j);
        if (glm::dot(ab, ab) > 0.98) chart = -1;
      }
      points[size_t(i)] = p;
      charts[size_t(i)] = chart;
    }
  }

  Vec3 CornerDirection(int face, int i, int j) const {
    if (in_ == Layout::LatLong) {
      const double st = sinTheta_[size_t(j)];
      return {cosPhi_[size_t(i)] * st, cosTheta_[size_t(j)], sinPhi_[size_t(i)] * st};
    }
    return InputDirection(face, i, j);
  }

  // Cuts input texel (face, i, j) into its overlaps with the output texels, appending those that
  // are wanted to `pieces`.
  void CutTexel(int face, int i, int j, Scratch& s, std::vector<Piece>& local, std::vector<Piece>& pieces) const {
    const double omegaIn = inOmega_.At(face, i, j);
    if (!(omegaIn > 0.0)) return;
    if (anyFar_ && need_[CentreTexel(face, i, j)] == OutputNeed::Far) return;
    local.clear();
    double total = 0.0;
    bool cut;
    if (in_ == out_) {
      cut = DistributeSameLayout(face, i, j, s, local);
    } else {
      Outline(face, i, j, omegaIn, s.outline);
      cut = s.outline.size() >= 3 && Distribute(s, local);
    }
    if (cut) {
      for (const Piece& p : local) total += p.weight;
    }
    const double scale = total != 0.0 ? omegaIn / total : 0.0;
    if (!(std::isfinite(scale) && std::abs(std::abs(scale) - 1.0) < 0.25)) {
      // Degenerate geometry: the whole texel to the output texel at its centre.
      local.clear();
      local.push_back({CentreTexel(face, i, j), 0, omegaIn});
    } else {
      for (Piece& p : local) p.weight *= scale;  // also fixes the orientation's sign
    }
    for (const Piece& p : local)
      if (need_[p.out] == OutputNeed::Exact) pieces.push_back({p.out, uint32_t(i), p.weight});
  }

 private:
  Vec3 InputDirection(int face, double x, double y) const {
    if (IsDiscLayout(in_)) {
      // A disc's rim is the single direction −Z; keep the azimuth it is reached from (both disc
      // maps keep ψ), so that a disc output can tell where along its own rim the point lies.
      const Vec2 ab = PixelToDisc(sw_, sh_, x, y);
      const double r = glm::length(ab);
      if (r >= 1.0) return {kRimOffset * ab.x / r, kRimOffset * ab.y / r, -1.0};
    }
    return TexelPointToDirection(in_, sw_, sh_, {face, x, y});
  }

  uint32_t OutputIndex(int face, int x, int y) const { return uint32_t((size_t(face) * oh_ + y) * ow_ + x); }

  uint32_t CentreTexel(int face, int i, int j) const {
    const TexelPoint p = DirectionToTexelPoint(out_, ow_, oh_, InputDirection(face, i + 0.5, j + 0.5));
    return OutputIndex(p.face, std::clamp(int(p.x), 0, ow_ - 1), std::clamp(int(p.y), 0, oh_ - 1));
  }

  // Parameters t in (0, 1) along the edge a → b (pixel coordinates of the input) where the input
  // mapping has a kink: the octahedral folds, a disc's rim.
  int Kinks(const Vec2& a, const Vec2& b, double* t) const {
    int n = 0;
    auto add = [&](double v) {
      if (v > 1e-12 && v < 1.0 - 1e-12 && n < kMaxKinks) t[n++] = v;
    };
    if (in_ == Layout::Octahedral) {
      // In p = 2·uv − 1: the axes and the four lines ±p.x ± p.y = 1.
      const Vec2 pa{2.0 * a.x / sw_ - 1.0, 2.0 * a.y / sh_ - 1.0}, pb{2.0 * b.x / sw_ - 1.0, 2.0 * b.y / sh_ - 1.0};
      const Vec2 e = pb - pa;
      if (e.x != 0.0) add(-pa.x / e.x);
      if (e.y != 0.0) add(-pa.y / e.y);
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0}) {
          const double den = sx * e.x + sy * e.y;
          if (den == 0.0) continue;
          const double v = (1.0 - sx * pa.x - sy * pa.y) / den;
          const Vec2 p = pa + v * e;
          if (p.x * sx >= -1e-12 && p.y * sy >= -1e-12) add(v);
        }
    } else if (IsDiscLayout(in_)) {
      const Vec2 pa = PixelToDisc(sw_, sh_, a.x, a.y), pb = PixelToDisc(sw_, sh_, b.x, b.y);
      const Vec2 e = pb - pa;
      const double qa = glm::dot(e, e), qb = 2.0 * glm::dot(pa, e), qc = glm::dot(pa, pa) - 1.0;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (qa > 0.0 && disc > 0.0) {
        const double sq = std::sqrt(disc);
        add((-qb - sq) / (2.0 * qa));
        add((-qb + sq) / (2.0 * qa));
      }
    }
    std::sort(t, t + n);
    return n;
  }

  // Pixel coordinates in a planar output chart (lat-long unwrapped to within half a turn of `near`).
  Vec2 PlanarPoint(const Vec3& d, double near) const {
    if (out_ == Layout::LatLong) {
      const Vec2 uv = DirectionToLatLong(d);  // to 3e-9 rad: far below what the rescaling absorbs
      double u = uv.x * ow_;
      u += ow_ * std::round((near - u) / ow_);
      return {u, uv.y * oh_};
    }
    const TexelPoint p = DirectionToTexelPoint(out_, ow_, oh_, d);
    return {p.x, p.y};
  }

  bool AtPole(const Vec3& d) const { return std::hypot(d.x, d.z) <= 1e-12 * std::abs(d.y); }

  // How many chords the input edge a → b needs in the output chart: the sliver between the edge
  // and one chord is ~2/3 · (deviation of its midpoint) · length, and shrinks as 1/n².
  int Chords(int face, const Vec2& a, const Vec2& b, const Vec3& da, const Vec3& db, double omegaIn) const {
    const Vec2 m = 0.5 * (a + b);
    const Vec3 dm = InputDirection(face, m.x, m.y);
    double sliver;
    if (gnomonicOut_) {
      const Vec3 normal = glm::cross(da, db);
      const double length = glm::length(normal);
      if (length < 1e-15) return 1;
      // |dm · n̂| is the midpoint's angle off the chord's great circle, |n| the chord's length.
      sliver = (2.0 / 3.0) * std::abs(glm::dot(dm, normal));
    } else {
      if (out_ == Layout::LatLong && (AtPole(dm) || (AtPole(da) && AtPole(db)))) return 1;
      // A lat-long pole stands for the pole row at the longitude of the edge's other end (exact
      // for a meridian, see DistributeLatLong): measure the edge's departure from that.
      const bool poleA = out_ == Layout::LatLong && AtPole(da), poleB = out_ == Layout::LatLong && AtPole(db);
      Vec2 pa = poleA ? Vec2{} : PlanarPoint(da, 0.0);
      Vec2 pb = poleB ? Vec2{} : PlanarPoint(db, pa.x);
      if (poleA) pa = {pb.x, da.y > 0 ? 0.0 : double(oh_)};
      if (poleB) pb = {pa.x, db.y > 0 ? 0.0 : double(oh_)};
      const Vec2 pm = PlanarPoint(dm, poleA ? pb.x : pa.x);
      const Vec2 e = pb - pa;
      const double length = glm::length(e);
      if (length < 1e-12) return 1;
      const Vec2 q = pm - pa;
      const double deviation = std::abs(e.x * q.y - e.y * q.x) / length;
      sliver = (2.0 / 3.0) * deviation * length * TexelJacobian(out_, ow_, oh_, {0, pm.x, pm.y});
    }
    const double n = std::ceil(std::sqrt(sliver / (tolerance_ * omegaIn)));
    return std::isfinite(n) ? std::clamp(int(n), 1, kMaxChordsPerEdge) : kMaxChordsPerEdge;
  }

  // The outline of input texel (face, i, j) as directions, in order around the texel.
  void Outline(int face, int i, int j, double omegaIn, Polygon3& outline) const {
    if (in_ == Layout::LatLong && !IsDiscLayout(out_)) return LatLongOutline(i, j, omegaIn, outline);
    outline.clear();
    const Vec2 corners[4] = {{i, j}, {i + 1.0, j}, {i + 1.0, j + 1.0}, {i, j + 1.0}};
    for (int e = 0; e < 4; ++e) {
      const Vec2 a = corners[e], b = corners[(e + 1) % 4];
      std::array<double, 10> t{};
      const int kinks = Kinks(a, b, t.data() + 1);
      t[size_t(kinks) + 1] = 1.0;
      for (int k = 0; k <= kinks; ++k) {
        const Vec2 pa = a + t[k] * (b - a), pb = a + t[k + 1] * (b - a);
        const Vec3 da = InputDirection(face, pa.x, pa.y);
        const int n = straight_ ? 1 : Chords(face, pa, pb, da, InputDirection(face, pb.x, pb.y), omegaIn);
        outline.push_back(da);
        for (int c = 1; c < n; ++c) {
          const Vec2 p = pa + (double(c) / n) * (pb - pa);
          outline.push_back(InputDirection(face, p.x, p.y));
        }
      }
    }
    // Drop repeated points (a lat-long texel's corners at a pole, a disc texel's beyond the rim).
    size_t w = 0;
    for (size_t k = 0; k < outline.size(); ++k)
      if (w == 0 || glm::length(outline[k] - outline[w - 1]) > 1e-14) outline[w++] = outline[k];
    while (w > 1 && glm::length(outline[w - 1] - outline[0]) <= 1e-14) --w;
    outline.resize(w);
  }

  // The same for a lat-long texel, where the output chart keeps meridians straight (cube and
  // octahedral: great circles; lat-long: columns): the side edges need no chords, and the points
  // along the top and bottom parallels are the corners' directions turned about the pole, with
  // no trigonometry per point.
  void LatLongOutline(int i, int j, double omegaIn, Polygon3& outline) const {
    outline.clear();
    const double delta = kTwoPi / sw_;
    for (int edge = 0; edge < 2; ++edge) {
      // Top edge left to right, then bottom edge right to left (the sides join them).
      const int row = j + edge;
      const double st = sinTheta_[size_t(row)], ct = cosTheta_[size_t(row)];
      const int from = edge == 0 ? i : i + 1;
      const double step = edge == 0 ? delta : -delta;
      const double c0 = cosPhi_[size_t(from)], s0 = sinPhi_[size_t(from)];
      const int to = edge == 0 ? i + 1 : i;
      const Vec3 da{c0 * st, ct, s0 * st};
      const Vec3 db{cosPhi_[size_t(to)] * st, ct, sinPhi_[size_t(to)] * st};
      if (st == 0.0) {  // the pole: one vertex
        outline.push_back(da);
        continue;
      }
      const double ch = std::cos(0.5 * step), sh = std::sin(0.5 * step);
      const Vec3 dm{(c0 * ch - s0 * sh) * st, ct, (s0 * ch + c0 * sh) * st};
      const Vec3 normal = glm::cross(da, db);
      // The chords are moved off the row by the mean of their sag (below), which leaves far less
      // misplaced area than chords through the row's own points: a quarter as many do better
      // (tests/resample/exact_area_test.cpp, worst corpus RMS against the exact area average:
      // 1.9e-6 this way, 4.8e-6 with 4× as many plain chords).
      const double sliver = (2.0 / 3.0) / 16.0 * std::abs(glm::dot(dm, normal));
      const double chords = std::ceil(std::sqrt(sliver / (tolerance_ * omegaIn)));
      const int n = std::isfinite(chords) ? std::clamp(int(chords), 1, kMaxChordsPerEdge) : kMaxChordsPerEdge;
      // A chord bulges towards the pole by σ = δ² sin θ cos θ / 8 (δ = its longitude span) at its
      // middle, 2σ/3 on average: the whole polyline moves towards the equator by that, so that
      // each chord's sliver is as much on one side of the row as on the other.
      const double d = step / n, shifted = kPi * row / sh_ + d * d * std::sin(2.0 * kPi * row / sh_) / 24.0;
      const double sts = std::sin(shifted), cts = std::cos(shifted);
      outline.push_back({c0 * sts, cts, s0 * sts});
      if (n > 1) {
        const double cs = std::cos(d), ss = std::sin(d);
        double c = c0, sn = s0;
        for (int k = 1; k < n; ++k) {
          const double nc = c * cs - sn * ss;
          sn = sn * cs + c * ss;
          c = nc;
          outline.push_back({c * sts, cts, sn * sts});
        }
      }
      outline.push_back({cosPhi_[size_t(to)] * sts, cts, sinPhi_[size_t(to)] * sts});
    }
  }

  // Cuts the outline into pieces per output texel (weights signed, unscaled). False where the
  // geometry is degenerate (no vertex off a pole or the rim).
  bool Distribute(Scratch& s, std::vector<Piece>& local) const {
    switch (out_) {
      case Layout::Cube: return DistributeCube(s, local);
      case Layout::Octahedral: return DistributeOctahedral(s, local);
      case Layout::LatLong: return DistributeLatLong(s, local);
      case Layout::MirrorBall:
      case Layout::Angular: return DistributeDisc(s, local);
    }
    return false;
  }

  // The solid angle of a piece of the output chart (pixel coordinates) in `chart` (the cube face,
  // or the octant: bits x < 0, y < 0, z < 0). Only the ratios between the pieces of one input
  // texel matter (they are rescaled to its exact solid angle), so for the smooth charts a
  // second-order rule is plenty: ∫ J ≈ A·J(c) + ½ Σ ∂²J/∂x_a∂x_b · I_ab with the piece's area A,
  // centroid c and central second moments I (exact for a quadratic Jacobian; the error is fourth
  // order in the piece's size, far below 1e-6 of a texel). Disc charts, whose Jacobian stops at the
  // rim, take the exact contour integral.
  double PieceSolidAngle(int chart, const Polygon2& cell, Scratch& s) const {
    if (IsDiscLayout(out_)) {
      s.ab.clear();
      bool nearRim = false;
      for (const Vec2& p : cell) {
        s.ab.push_back(PixelToDisc(ow_, oh_, p.x, p.y));
        nearRim |= glm::dot(s.ab.back(), s.ab.back()) > 0.96;
      }
      if (nearRim) return DiscPolygonSolidAngle(s.ab.data(), int(s.ab.size()), potential_);
    }
    // Moments relative to the first vertex, for precision.
    double a2 = 0.0, mx = 0.0, my = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
    const size_t n = cell.size();
    const Vec2 o = cell[0];
    for (size_t k = 0; k < n; ++k) {
      const Vec2 p = cell[k] - o, q = cell[k + 1 == n ? 0 : k + 1] - o;
      const double c = p.x * q.y - q.x * p.y;
      a2 += c;
      mx += c * (p.x + q.x);
      my += c * (p.y + q.y);
      sxx += c * (p.x * p.x + p.x * q.x + q.x * q.x);
      syy += c * (p.y * p.y + p.y * q.y + q.y * q.y);
      sxy += c * (p.x * q.y + 2.0 * p.x * p.y + 2.0 * q.x * q.y + q.x * p.y);
    }
    if (a2 == 0.0) return 0.0;
    const double area = 0.5 * a2, cx = mx / (3.0 * a2), cy = my / (3.0 * a2);
    const double ixx = sxx / 12.0 - area * cx * cx, iyy = syy / 12.0 - area * cy * cy, ixy = sxy / 24.0 - area * cx * cy;
    const double x = o.x + cx, y = o.y + cy;
    double j = 0.0, jxx = 0.0, jyy = 0.0, jxy = 0.0;
    switch (out_) {
      case Layout::LatLong: {
        const double k = kPi / oh_;
        j = TexelJacobian(out_, ow_, oh_, {0, x, y});
        jyy = -k * k * j;
        break;
      }
      case Layout::Cube:
      case Layout::Octahedral: {
        // J = K q^(−3/2) with q = |v|² and v affine in the pixel coordinates (a face of the cube
        // or of the octahedron): ∂²J = K (15/4 q^(−7/2) ∂q ∂qᵀ − 3/2 q^(−5/2) ∂²q).
        const double ux = 2.0 / ow_, uy = 2.0 / oh_;  // d(p)/d(pixel)
        Vec3 v, vx, vy;                               // v and its derivatives per pixel
        const double px = ux * x - 1.0, py = uy * y - 1.0;
        if (out_ == Layout::Cube) {
          v = CubeToDirection(CubeFace(chart), x / ow_, y / oh_);
          vx = CubeToDirection(CubeFace(chart), (x + 1.0) / ow_, y / oh_) - v;
          vy = CubeToDirection(CubeFace(chart), x / ow_, (y + 1.0) / oh_) - v;
        } else {
          const double sx = chart & 1 ? -1.0 : 1.0, sy = chart & 2 ? -1.0 : 1.0;
          if (chart & 4) {
            v = {(1.0 - sy * py) * sx, (1.0 - sx * px) * sy, 1.0 - sx * px - sy * py};
            vx = Vec3{0.0, -sx * sy, -sx} * ux;
            vy = Vec3{-sx * sy, 0.0, -sy} * uy;
          } else {
            v = {px, py, 1.0 - sx * px - sy * py};
            vx = Vec3{1.0, 0.0, -sx} * ux;
            vy = Vec3{0.0, 1.0, -sy} * uy;
          }
        }
        const double q = glm::dot(v, v);
        const double qx = 2.0 * glm::dot(v, vx), qy = 2.0 * glm::dot(v, vy);
        const double qxx = 2.0 * glm::dot(vx, vx), qyy = 2.0 * glm::dot(vy, vy), qxy = 2.0 * glm::dot(vx, vy);
        const double q32 = q * std::sqrt(q);
        // dω = |v · (vx × vy)| / |v|³: v · (vx × vy) is constant on a plane of the face.
        const double c = std::abs(glm::dot(v, glm::cross(vx, vy)));
        j = c / q32;
        const double a = 3.75 * c / (q32 * q * q), b = 1.5 * c / (q32 * q);
        jxx = a * qx * qx - b * qxx;
        jyy = a * qy * qy - b * qyy;
        jxy = a * qx * qy - b * qxy;
        break;
      }
      case Layout::MirrorBall:
      case Layout::Angular: {
        // Smooth inside the rim: its Hessian by central differences over half a pixel.
        const double h = 0.5;
        auto at = [&](double dx, double dy) { return TexelJacobian(out_, ow_, oh_, {0, x + dx, y + dy}); };
        j = at(0, 0);
        jxx = (at(h, 0) - 2.0 * j + at(-h, 0)) / (h * h);
        jyy = (at(0, h) - 2.0 * j + at(0, -h)) / (h * h);
        jxy = (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4.0 * h * h);
        break;
      }
    }
    return area * j + 0.5 * (jxx * ixx + 2.0 * jxy * ixy + jyy * iyy);
  }

  // The same layout at another size: the input texel is a rectangle of the output's own chart,
  // scaled (a face stays a face), exact whatever the layout.
  bool DistributeSameLayout(int face, int i, int j, Scratch& s, std::vector<Piece>& local) const {
    const double sx = double(ow_) / sw_, sy = double(oh_) / sh_;
    s.chart.assign({{i * sx, j * sy}, {(i + 1) * sx, j * sy}, {(i + 1) * sx, (j + 1) * sy}, {i * sx, (j + 1) * sy}});
    if (out_ == Layout::Octahedral) {
      // Split along the folds, where the octahedron's faces meet: each piece lies on one face.
      for (int o = 0; o < 4; ++o) {
        const double qx = o & 1 ? -1.0 : 1.0, qy = o & 2 ? -1.0 : 1.0;
        for (double side : {1.0, -1.0}) {
          ClipAxis(s.chart, s.band, 0, 0.5 * ow_, qx > 0);
          ClipAxis(s.band, s.tmp, 1, 0.5 * oh_, qy > 0);
          if (s.tmp.empty()) break;
          // Keep side · (qx·p.x + qy·p.y) ≤ side in p = 2·pixel/N − 1 coordinates.
          Polygon2 piece;
          const size_t m = s.tmp.size();
          for (size_t k = 0; k < m; ++k) {
            const Vec2 a = s.tmp[k], b = s.tmp[(k + 1) % m];
            auto f = [&](const Vec2& p) { return side * (qx * (2.0 * p.x / ow_ - 1.0) + qy * (2.0 * p.y / oh_ - 1.0) - 1.0); };
            const double fa = f(a), fb = f(b);
            if (fa <= 0.0) piece.push_back(a);
            if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) piece.push_back(a + (fa / (fa - fb)) * (b - a));
          }
          if (piece.size() < 3) continue;
          s.rest.clear();
          const int octant = int(qx < 0) | (int(qy < 0) << 1) | (int(side < 0) << 2);
          ClipToGrid(piece, ow_, oh_, false, s, [&](int x, int y, const Polygon2& cell) {
            local.push_back({OutputIndex(0, x, y), 0, PieceSolidAngle(octant, cell, s)});
          });
        }
      }
      return true;
    }
    ClipToGrid(s.chart, ow_, oh_, Traits(out_).wrapsAround, s, [&](int x, int y, const Polygon2& cell) {
      local.push_back({OutputIndex(face, x, y), 0, PieceSolidAngle(face, cell, s)});
    });
    return true;
  }

  bool DistributeCube(Scratch& s, std::vector<Piece>& local) const {
    int first = -1;
    bool oneFace = true;
    for (const Vec3& v : s.outline) {
      const int f = int(DirectionToCube(v).face);
      if (first < 0) first = f;
      oneFace &= f == first;
    }
    for (int f = 0; f < 6; ++f) {
      if (oneFace && f != first) continue;
      const int axis = f / 2;
      const double sign = f % 2 ? -1.0 : 1.0;
      const Polygon3* poly = &s.outline;
      if (!oneFace) {
        Vec3 major{0, 0, 0};
        major[axis] = sign;
        bool any = false;
        for (const Vec3& v : s.outline) any |= glm::dot(v, major) > 0.0;
        if (!any) continue;
        s.clipA = s.outline;
        for (int other = 0; other < 3 && !s.clipA.empty(); ++other) {
          if (other == axis) continue;
          for (double side : {-1.0, 1.0}) {
            Vec3 n = major;
            n[other] = side;
            ClipPlane(s.clipA, s.clipB, n);
            std::swap(s.clipA, s.clipB);
            if (s.clipA.empty()) break;
          }
        }
        if (s.clipA.empty()) continue;
        poly = &s.clipA;
      }
      s.chart.clear();
      for (const Vec3& v : *poly) {
        const Vec2 c = ProjectToCubeFace(f, v);
        s.chart.push_back({0.5 * (c.x + 1.0) * ow_, 0.5 * (c.y + 1.0) * oh_});
      }
      ClipToGrid(s.chart, ow_, oh_, false, s, [&](int x, int y, const Polygon2& cell) {
        local.push_back({OutputIndex(f, x, y), 0, PieceSolidAngle(f, cell, s)});
      });
    }
    return true;
  }

  bool DistributeOctahedral(Scratch& s, std::vector<Piece>& local) const {
    auto octant = [](const Vec3& v) { return int(v.x < 0) | (int(v.y < 0) << 1) | (int(v.z < 0) << 2); };
    const int first = octant(s.outline[0]);
    bool oneOctant = true;
    for (const Vec3& v : s.outline) oneOctant &= octant(v) == first;
    for (int o = 0; o < 8; ++o) {
      if (oneOctant && o != first) continue;
      const Vec3 sign{o & 1 ? -1.0 : 1.0, o & 2 ? -1.0 : 1.0, o & 4 ? -1.0 : 1.0};
      const Polygon3* poly = &s.outline;
      if (!oneOctant) {
        s.clipA = s.outline;
        for (int axis = 0; axis < 3 && !s.clipA.empty(); ++axis) {
          Vec3 n{0, 0, 0};
          n[axis] = sign[axis];
          ClipPlane(s.clipA, s.clipB, n);
          std::swap(s.clipA, s.clipB);
        }
        if (s.clipA.empty()) continue;
        poly = &s.clipA;
      }
      s.chart.clear();
      for (const Vec3& v : *poly) {
        const double l1 = sign.x * v.x + sign.y * v.y + sign.z * v.z;
        Vec2 p{v.x / l1, v.y / l1};
        if (sign.z < 0.0) p = Vec2{(1.0 - std::abs(p.y)) * sign.x, (1.0 - std::abs(p.x)) * sign.y};
        s.chart.push_back({0.5 * (p.x + 1.0) * ow_, 0.5 * (p.y + 1.0) * oh_});
      }
      ClipToGrid(s.chart, ow_, oh_, false, s, [&](int x, int y, const Polygon2& cell) {
        local.push_back({OutputIndex(0, x, y), 0, PieceSolidAngle(o, cell, s)});
      });
    }
    return true;
  }

  bool DistributeLatLong(Scratch& s, std::vector<Piece>& local) const {
    const Polygon3& v = s.outline;
    const size_t n = v.size();
    size_t start = n;
    for (size_t k = 0; k < n; ++k)
      if (!AtPole(v[k])) {
        start = k;
        break;
      }
    if (start == n) return false;
    Polygon2& chart = s.chart;
    chart.clear();
    double meanY = 0.0;
    double u = PlanarPoint(v[start], 0.0).x;
    for (size_t step = 0; step < n; ++step) {
      const Vec3& d = v[(start + step) % n];
      meanY += d.y;
      if (AtPole(d)) {
        // The edges into and out of a pole are meridians: the pole is the stretch of the pole row
        // between their longitudes.
        const double pole = d.y > 0.0 ? 0.0 : double(oh_);
        const Vec2 next = PlanarPoint(v[(start + step + 1) % n], u);
        chart.push_back({u, pole});
        chart.push_back({next.x, pole});
        u = next.x;
        continue;
      }
      const Vec2 p = PlanarPoint(d, u);
      chart.push_back(p);
      u = p.x;
    }
    // Back at the start: a whole turn of longitude means a pole lies inside the outline.
    const Vec2 first = chart[0];
    const double close = first.x + ow_ * std::round((u - first.x) / ow_);
    if (close != first.x) {
      const double pole = meanY > 0.0 ? 0.0 : double(oh_);
      chart.push_back({close, first.y});
      chart.push_back({close, pole});
      chart.push_back({first.x, pole});
    }
    ClipToGrid(chart, ow_, oh_, true, s, [&](int x, int y, const Polygon2& cell) {
      local.push_back({OutputIndex(0, x, y), 0, PieceSolidAngle(0, cell, s)});
    });
    return true;
  }

  bool AtMinusZ(const Vec3& d) const { return d.z < 0.0 && std::hypot(d.x, d.y) <= 10.0 * kRimOffset * -d.z; }

  // Points of a disc chart beyond the rim (r = 1.5) from angle psi0 to psi1, both excluded, at most
  // 45° apart, so that every chord between them stays outside the disc, where the disc's solid
  // angle form vanishes: a stretch of rim costs nothing and needs no exact arc.
  void OutsideArc(double psi0, double psi1, Polygon2& chart) const {
    const int steps = std::max(1, int(std::ceil(std::abs(psi1 - psi0) / (0.25 * kPi))));
    for (int k = 0; k <= steps; ++k) {
      const double psi = psi0 + (psi1 - psi0) * k / steps;
      chart.push_back(DiscToPixel(ow_, oh_, {1.5 * std::cos(psi), 1.5 * std::sin(psi)}));
    }
  }

  bool DistributeDisc(Scratch& s, std::vector<Piece>& local) const {
    // The disc's rim is the single direction −Z. A vertex there becomes a point beyond the rim at
    // its azimuth ψ (or, where it has none, the stretch of rim between its edges' ψ: great
    // circles through −Z keep ψ), consecutive ones joined round the outside. An outline around
    // −Z (its chart winds once about the centre while it lies in the −z hemisphere) is the
    // region between its chart curve and the rim.
    const Polygon3& v = s.outline;
    const size_t n = v.size();
    size_t start = n;
    for (size_t k = 0; k < n; ++k)
      if (!AtMinusZ(v[k])) {
        start = k;
        break;
      }
    if (start == n) return false;
    auto psiOf = [](const Vec3& d) { return std::atan2(d.y, d.x); };
    // A disc input's rim point carries its azimuth (see InputDirection); any other direction at
    // −Z (a cube's or lat-long's texel corner) takes its edges' instead.
    auto hasPsi = [](const Vec3& d) { return std::hypot(d.x, d.y) > 0.5 * kRimOffset * -d.z; };
    s.chart.clear();
    double winding = 0.0, meanZ = 0.0, previous = 0.0;
    bool rim = false, onRim = false;
    double rimPsi = 0.0;
    for (size_t step = 0; step < n; ++step) {
      const size_t k = (start + step) % n;
      const Vec3& d = v[k];
      meanZ += d.z;
      if (AtMinusZ(d)) {
        rim = true;
        double psi0, psi1;
        if (hasPsi(d)) {
          psi0 = onRim ? rimPsi : psiOf(d);
          psi1 = psiOf(d);
        } else {
          const Vec3& before = v[(k + n - 1) % n];
          const Vec3& after = v[(k + 1) % n];
          psi0 = onRim ? rimPsi : psiOf(before);
          psi1 = psiOf(after);
        }
        psi1 += kTwoPi * std::round((psi0 - psi1) / kTwoPi);  // the short way round
        OutsideArc(psi0, psi1, s.chart);
        onRim = true;
        rimPsi = psi1;
        continue;
      }
      onRim = false;
      const Vec2 p = PlanarPoint(d, 0.0);
      const Vec2 ab = PixelToDisc(ow_, oh_, p.x, p.y);
      const double angle = std::atan2(ab.y, ab.x);
      if (step > 0) winding += std::remainder(angle - previous, kTwoPi);
      previous = angle;
      s.chart.push_back(p);
    }
    if (!rim) {
      const Vec2 first = PixelToDisc(ow_, oh_, s.chart[0].x, s.chart[0].y);
      winding += std::remainder(std::atan2(first.y, first.x) - previous, kTwoPi);
      if (std::abs(winding) > kPi && meanZ < 0.0) {
        // −Z inside: the chart curve, then once round outside the rim the other way.
        const Vec2 chartStart = s.chart[0];
        const Vec2 ab = PixelToDisc(ow_, oh_, chartStart.x, chartStart.y);
        const double psi = std::atan2(ab.y, ab.x), turn = winding > 0 ? -kTwoPi : kTwoPi;
        s.chart.push_back(chartStart);
        OutsideArc(psi, psi + turn, s.chart);
      }
    }
    ClipToGrid(s.chart, ow_, oh_, false, s, [&](int x, int y, const Polygon2& cell) {
      s.ab.clear();
      for (const Vec2& p : cell) s.ab.push_back(PixelToDisc(ow_, oh_, p.x, p.y));
      local.push_back({OutputIndex(0, x, y), 0, DiscPolygonSolidAngle(s.ab.data(), int(s.ab.size()), potential_)});
    });
    return true;
  }

  Layout in_;
  int sw_, sh_;
  Layout out_;
  int ow_, oh_;
  const std::vector<OutputNeed>& need_;
  double tolerance_;
  SolidAngleTable inOmega_;
  bool gnomonicOut_ = false, straight_ = false, anyFar_ = false;
  DiscPotential potential_ = nullptr;
  std::vector<double> cosPhi_, sinPhi_, sinTheta_, cosTheta_;  // lat-long input corners
};

}  // namespace

RemapSums ConservativeRemap(const EnvMap& source, Layout layout, int width, int height, const std::vector<OutputNeed>& need, double edgeTolerance) {
  const Remapper remapper(source, layout, width, height, need, edgeTolerance);
  RemapSums sums;
  sums.sum.assign(need.size() * 3, 0.0);
  sums.weight.assign(need.size(), 0.0);
  const int sh = source.Height();
  const int rows = source.FaceCount() * sh;
  // Blocks of rows are cut in parallel, each row into its own list, then summed in row order: the
  // same bits for any thread count, with memory for one block of pieces only.
  constexpr int kBlock = 64;
  std::vector<std::vector<Remapper::Piece>> rowPieces(kBlock);
  for (int r0 = 0; r0 < rows; r0 += kBlock) {
    const int r1 = std::min(rows, r0 + kBlock);
    tbb::parallel_for(tbb::blocked_range<int>(r0, r1), [&](const tbb::blocked_range<int>& range) {
      Scratch scratch;
      std::vector<Remapper::Piece> local;
      for (int r = range.begin(); r < range.end(); ++r) {
        std::vector<Remapper::Piece>& pieces = rowPieces[size_t(r - r0)];
        pieces.clear();
        remapper.CutRow(r / sh, r % sh, scratch, local, pieces);
      }
    });
    for (int r = r0; r < r1; ++r) {
      const Image& face = source.faces[size_t(r / sh)];
      for (const Remapper::Piece& p : rowPieces[size_t(r - r0)]) {
        const float* texel = face.Texel(int(p.column), r % sh);
        double* sum = &sums.sum[size_t(p.out) * 3];
        for (int c = 0; c < 3; ++c) sum[c] += p.weight * texel[c];
        sums.weight[p.out] += p.weight;
      }
    }
  }
  return sums;
}

}  // namespace probebake
