#include "probebake/resample/latlong_over_cube.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "probebake/core/error.h"
#include "probebake/core/large_buffer.h"
#include "probebake/sphere/cube.h"

namespace probebake {
namespace {

// ∮ G dφ along one edge, per channel: R, G, B, and 1 (whose G is 1 − cos θ: the solid angle).
using Integral = std::array<double, 4>;

// F = asin(h) at a point of an edge (F(φ) = ∫ cos θ dφ), kept as its sine and cosine: the rise of F
// between two close points is then a short series in the sine of the difference, where two asin
// would cost twice as long (the edges' inner loop).
struct Primitive {
  double h, k;  // sin F, cos F
  static Primitive At(double h) {
    h = std::clamp(h, -1.0, 1.0);
    return {h, std::sqrt(std::max(0.0, (1.0 - h) * (1.0 + h)))};
  }
  // F(b) − F(a): asin y, y = sin(F(b) − F(a)), by its series to y⁹ (error < 3e-15 relative below 0.05).
  static double Rise(const Primitive& a, const Primitive& b) {
    const double y = b.h * a.k - a.h * b.k;
    if (std::abs(y) >= 0.05) return std::asin(b.h) - std::asin(a.h);
    const double y2 = y * y;
    return y * (1.0 + y2 * (1.0 / 6.0 + y2 * (3.0 / 40.0 + y2 * (5.0 / 112.0 + y2 * (35.0 / 1152.0)))));
  }
};

// An angle's difference taken the short way round, in [−π, π].
double ShortTurn(double d) { return d > kPi ? d - kTwoPi : d < -kPi ? d + kTwoPi : d; }

Integral& operator+=(Integral& a, const Integral& b) {
  for (int c = 0; c < 4; ++c) a[c] += b[c];
  return a;
}

// A cube texel corner: its direction (on the cube, not normalised) and longitude.
struct Corner {
  Vec3 d;
  double phi, cosPhi, sinPhi;
  int row;  // of the map
};

class ContourIntegrator {
 public:
  explicit ContourIntegrator(const EnvMap& map) : map_(map), w_(map.Width()), h_(map.Height()) {
    PROBEBAKE_CHECK(map.layout == Layout::LatLong, "lat-long over cube: the source must be a lat-long map");
    columnStep_ = kTwoPi / w_;
    for (int k = 0; k <= w_; ++k) {
      const double phi = kTwoPi * (double(k) / w_ - 0.5);  // CONVENTIONS.md: φ = 2π(u − 0.5)
      columnCos_.push_back(std::cos(phi));
      columnSin_.push_back(std::sin(phi));
    }
    for (int r = 0; r <= h_; ++r) {
      const double theta = kPi * r / h_;
      rowCos_.push_back(r == 0 ? 1.0 : r == h_ ? -1.0 : std::cos(theta));
      rowCot_.push_back(r == 0 ? HUGE_VAL : r == h_ ? -HUGE_VAL : std::cos(theta) / std::sin(theta));
    }
    // P, the column's integral above a row, at every kAnchorRows-th row (the rows between add their
    // few texels when asked: a table of every row would be 24 bytes per texel, and fresh memory
    // costs more here than those sums), and each column's whole integral: column blocks in
    // parallel, each column summed down on its own.
    for (int r = 0; r < h_; ++r) rowBand_.push_back(rowCos_[size_t(r)] - rowCos_[size_t(r) + 1]);
    anchors_.resize(size_t((h_ + kAnchorRows - 1) / kAnchorRows) * w_ * 3);
    columnTotal_.resize(size_t(w_) * 3);
    const Image& image = map.faces[0];
    tbb::parallel_for(0, (w_ + 63) / 64, [&](int block) {
      const int c0 = block * 64, c1 = std::min(w_, c0 + 64);
      std::vector<double> above(size_t(c1 - c0) * 3, 0.0);
      for (int r = 0; r < h_; ++r) {
        const double band = rowBand_[size_t(r)];
        for (int c = c0; c < c1; ++c) {
          const float* l = image.Texel(c, r);
          double* p = &above[size_t(c - c0) * 3];
          if (r % kAnchorRows == 0) std::copy(p, p + 3, &anchors_[(size_t(r / kAnchorRows) * w_ + c) * 3]);
          for (int ch = 0; ch < 3; ++ch) p[ch] += l[ch] * band;
        }
      }
      for (size_t k = 0; k < above.size(); ++k) columnTotal_[size_t(c0) * 3 + k] = above[k];
    });
    cumulative_.assign(size_t(w_ + 1) * 3, 0.0);
    for (int c = 0; c < w_; ++c)
      for (int ch = 0; ch < 3; ++ch)
        cumulative_[size_t(c + 1) * 3 + ch] = cumulative_[size_t(c) * 3 + ch] + columnTotal_[size_t(c) * 3 + ch] * columnStep_;
  }

  // ∫ G dφ along the great-circle arc p → q (shorter than half a turn).
  Integral Edge(const Corner& p, const Corner& q) const {
    Integral total{};
    const Vec3 n = glm::cross(p.d, q.d);
    if (n.y == 0.0) return total;  // a meridian (exactly so for the cube's, whose corners are exact)
    const double delta = ShortTurn(q.phi - p.phi);
    if (delta == 0.0) return total;
    // Integrate towards increasing φ, from `from` to `to`.
    const bool reversed = delta < 0.0;
    const Corner& from = reversed ? q : p;
    const Corner& to = reversed ? p : q;
    const double phiStart = from.phi, phiEnd = from.phi + std::abs(delta);
    const double ny = n.y, minusInverseNy = -1.0 / ny, slopeScale = (ny > 0.0 ? 1.0 : -1.0) / glm::length(n);
    // cot θ = g(φ) = −(n_x cos φ + n_z sin φ)/n_y; F(φ) = ∫ cos θ dφ = asin(h(φ)), h ∝ −g'(φ).
    auto cot = [&](double c, double s) { return (n.x * c + n.z * s) * minusInverseNy; };
    auto slope = [&](double c, double s) { return slopeScale * (n.z * c - n.x * s); };
    auto primitive = [&](double c, double s) { return Primitive::At(slope(c, s)); };
    const Primitive fStart = primitive(from.cosPhi, from.sinPhi), fEnd = primitive(to.cosPhi, to.sinPhi);
    const double hStart = fStart.h, hEnd = fEnd.h;
    total[3] = (phiEnd - phiStart) - Primitive::Rise(fStart, fEnd);
    // θ is monotone along the arc but for one extremum, where g' (and h) changes sign; φe, where θ
    // is least, and the rows' crossings need the arc's phase, found only where needed.
    double phiE = 0.0;
    bool phase = false;
    auto extremalPhi = [&]() {
      if (!phase) phiE = std::atan2(-n.z / ny, -n.x / ny), phase = true;
      return phiE;
    };
    double extremum = std::numeric_limits<double>::infinity(), cosX = 0.0, sinX = 0.0;
    if ((hStart > 0.0) != (hEnd > 0.0) && hStart != 0.0 && hEnd != 0.0) {
      // φe or φe + π (θ greatest), whichever lies on the arc.
      const double e = extremalPhi();
      extremum = e + kPi * std::ceil((phiStart - e) / kPi);
      const bool least = std::fmod(std::abs(std::round((extremum - e) / kPi)), 2.0) == 0.0;
      const double rxz = std::sqrt(n.x * n.x + n.z * n.z), sign = (least ? 1.0 : -1.0) * (ny > 0.0 ? -1.0 : 1.0);
      cosX = sign * n.x / rxz;
      sinX = sign * n.z / rxz;
      if (!(extremum > phiStart && extremum < phiEnd)) extremum = std::numeric_limits<double>::infinity();
    }
    // Unwrapped, below 1.5 w_: the arc ends within half a turn of its start (φ ≥ −π, x ≥ 0).
    int column = std::min(int(w_ * (phiStart / kTwoPi + 0.5)), w_ - 1);
    double phiA = phiStart;
    Primitive fA = fStart;
    int rowA = from.row;
    while (phiA < phiEnd) {
      // The segment ends at the next column boundary, extremum of θ or the arc's end.
      const double phiColumn = (column + 1) * columnStep_ - kPi;
      const int next = column + 1 < w_ ? column + 1 : column + 1 - w_;
      double phiB = phiEnd, cB = to.cosPhi, sB = to.sinPhi;
      Primitive fB = fEnd;
      bool nextColumn = false;
      if (phiColumn < phiB && phiColumn <= extremum) {
        phiB = std::max(phiColumn, phiA);  // (a start on the boundary may round to either side)
        cB = columnCos_[size_t(next)];
        sB = columnSin_[size_t(next)];
        fB = primitive(cB, sB);
        nextColumn = true;
      } else if (extremum < phiB) {
        phiB = extremum;
        cB = cosX, sB = sinX;
        fB = primitive(cB, sB);
        extremum = std::numeric_limits<double>::infinity();
      }
      // The row at B, walked from A's (θ is monotone between them): row r holds cot θ_r+1 ≤ g ≤ cot θ_r.
      const double gB = cot(cB, sB);
      int rowB = rowA;
      while (rowB + 1 < h_ && gB < rowCot_[size_t(rowB) + 1]) ++rowB;
      while (rowB > 0 && gB > rowCot_[size_t(rowB)]) --rowB;
      const int c = column < w_ ? column : column - w_;
      double u = phiA;
      Primitive fu = fA;
      int r = rowA;
      const int step = rowB > rowA ? 1 : -1;
      while (r != rowB) {
        const int boundary = step > 0 ? r + 1 : r;  // the row boundary crossed leaving row r
        // R cos(φ − φe) = cot θ_boundary, on the branch where θ moves the way it does here.
        const double kappa = std::clamp(rowCot_[size_t(boundary)] * std::abs(ny) / std::sqrt(n.x * n.x + n.z * n.z), -1.0, 1.0);
        double phi = extremalPhi() + (step > 0 ? 1.0 : -1.0) * std::acos(kappa);
        phi += kTwoPi * std::round((0.5 * (phiA + phiB) - phi) / kTwoPi);
        phi = std::clamp(phi, u, phiB);
        const Primitive fv = primitive(std::cos(phi), std::sin(phi));
        Piece(r, c, phi - u, Primitive::Rise(fu, fv), total);
        u = phi, fu = fv;
        r += step;
      }
      Piece(r, c, phiB - u, Primitive::Rise(fu, fB), total);
      phiA = phiB, fA = fB, rowA = rowB;
      if (nextColumn) ++column;
    }
    if (reversed)
      for (double& v : total) v = -v;
    return total;
  }

  // `near`: the row of a corner close by, to walk from (−1: none).
  Corner MakeCorner(const Vec3& d, int near) const {
    const double rho = std::sqrt(d.x * d.x + d.z * d.z), cosTheta = d.y / glm::length(d);
    int row = near;
    if (row < 0) row = std::clamp(int(std::acos(std::clamp(cosTheta, -1.0, 1.0)) * h_ / kPi), 0, h_ - 1);
    while (row + 1 < h_ && cosTheta < rowCos_[size_t(row) + 1]) ++row;  // row r: cos θ_r+1 ≤ cos θ ≤ cos θ_r
    while (row > 0 && cosTheta > rowCos_[size_t(row)]) --row;
    if (rho == 0.0) return {d, 0.0, 1.0, 0.0, row};  // a pole: only meridians leave it
    return {d, std::atan2(d.z, d.x), d.x / rho, d.z / rho, row};
  }

  // ∫ G dφ along the south pole's row from φa, turning by `delta`: G is each column's whole integral.
  Integral SouthPole(double phiA, double delta) const {
    Integral result{};
    for (int ch = 0; ch < 3; ++ch) result[ch] = AlongPole(phiA + delta, ch) - AlongPole(phiA, ch);
    result[3] = 2.0 * delta;
    return result;
  }
  Integral WholeSouthPole() const {
    return {cumulative_[size_t(w_) * 3], cumulative_[size_t(w_) * 3 + 1], cumulative_[size_t(w_) * 3 + 2], 2.0 * kTwoPi};
  }

 private:
  // ∫_u^v G dφ in texel (r, c): (P + L cos θ_r)(v − u) − L (F(v) − F(u)).
  void Piece(int r, int c, double dphi, double dF, Integral& total) const {
    if (dphi == 0.0 && dF == 0.0) return;
    const double* anchor = &anchors_[(size_t(r / kAnchorRows) * w_ + c) * 3];
    double p[3] = {anchor[0], anchor[1], anchor[2]};
    const Image& image = map_.faces[0];
    for (int k = r - r % kAnchorRows; k < r; ++k) {  // as the constructor sums them
      const float* l = image.Texel(c, k);
      for (int ch = 0; ch < 3; ++ch) p[ch] += l[ch] * rowBand_[size_t(k)];
    }
    const float* l = image.Texel(c, r);
    for (int ch = 0; ch < 3; ++ch) total[ch] += (p[ch] + l[ch] * rowCos_[size_t(r)]) * dphi - l[ch] * dF;
  }

  // ∫ of the column totals from φ = −π to φ (unwrapped, any turn).
  double AlongPole(double phi, int ch) const {
    const double x = w_ * (phi / kTwoPi + 0.5);
    const double turns = std::floor(x / w_), xr = x - turns * w_;
    const int k = std::clamp(int(xr), 0, w_ - 1);
    return turns * cumulative_[size_t(w_) * 3 + ch] + cumulative_[size_t(k) * 3 + ch] + (xr - k) * columnStep_ * columnTotal_[size_t(k) * 3 + ch];
  }

  const EnvMap& map_;
  int w_, h_;
  double columnStep_;
  std::vector<double> columnCos_, columnSin_, rowCos_, rowCot_;
  static constexpr int kAnchorRows = 4;
  std::vector<double> rowBand_;                                // cos θ_r − cos θ_r+1
  std::vector<double, LargeBufferAllocator<double>> anchors_;  // P at rows 0, kAnchorRows, ...
  std::vector<double> columnTotal_, cumulative_;
};

}  // namespace

void LatLongOverCube(const EnvMap& latlong, EnvMap& cube, std::vector<double>* solidAngles) {
  PROBEBAKE_CHECK(cube.layout == Layout::Cube && cube.Width() == cube.Height(), "lat-long over cube: the output must be a square cube");
  const ContourIntegrator contour(latlong);
  const int n = cube.Width();
  if (solidAngles) solidAngles->assign(size_t(6) * n * n, 0.0);
  constexpr int kBlockRows = 16;
  const int blocks = (n + kBlockRows - 1) / kBlockRows;
  tbb::parallel_for(0, 6 * blocks, [&](int task) {
    const int face = task / blocks, j0 = task % blocks * kBlockRows, j1 = std::min(n, j0 + kBlockRows);
    const int rows = j1 - j0;
    // The corners of rows j0..j1, the edges along them (i → i + 1) and down from them (j → j + 1).
    std::vector<Corner> corners(size_t(rows + 1) * (n + 1));
    for (int j = j0; j <= j1; ++j)
      for (int i = 0; i <= n; ++i) {
        Corner* k = &corners[size_t(j - j0) * (n + 1) + i];
        *k = contour.MakeCorner(CubeToDirection(CubeFace(face), double(i) / n, double(j) / n), i > 0 ? k[-1].row : -1);
      }
    auto corner = [&](int i, int j) -> const Corner& { return corners[size_t(j - j0) * (n + 1) + i]; };
    std::vector<Integral> across(size_t(rows + 1) * n), down(size_t(rows) * (n + 1));
    for (int j = j0; j <= j1; ++j)
      for (int i = 0; i < n; ++i) across[size_t(j - j0) * n + i] = contour.Edge(corner(i, j), corner(i + 1, j));
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i <= n; ++i) down[size_t(j - j0) * (n + 1) + i] = contour.Edge(corner(i, j), corner(i, j + 1));
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < n; ++i) {
        // Round the texel: (i, j) → (i + 1, j) → (i + 1, j + 1) → (i, j + 1).
        Integral s = across[size_t(j - j0) * n + i];
        s += down[size_t(j - j0) * (n + 1) + i + 1];
        const Integral& bottom = across[size_t(j + 1 - j0) * n + i];
        const Integral& left = down[size_t(j - j0) * (n + 1) + i];
        for (int c = 0; c < 4; ++c) s[c] -= bottom[c] + left[c];
        if (CubeFace(face) == CubeFace::NegY) {
          const std::array<const Corner*, 4> round = {&corner(i, j), &corner(i + 1, j), &corner(i + 1, j + 1), &corner(i, j + 1)};
          const auto atPole = [](const Corner& k) { return k.d.x == 0.0 && k.d.z == 0.0; };
          for (int k = 0; k < 4; ++k)
            if (atPole(*round[k])) {
              // The outline passes the pole: along the pole row from the meridian in to the one out.
              const Corner& before = *round[(k + 3) % 4];
              const Corner& after = *round[(k + 1) % 4];
              s += contour.SouthPole(before.phi, ShortTurn(after.phi - before.phi));
            }
          if (n % 2 == 1 && i == n / 2 && j == n / 2) {
            // The pole inside: the outline winds once round it, closed along the pole row the other way.
            double winding = 0.0;
            for (int k = 0; k < 4; ++k) winding += ShortTurn(round[(k + 1) % 4]->phi - round[k]->phi);
            const Integral whole = contour.WholeSouthPole();
            for (int c = 0; c < 4; ++c) s[c] -= (winding > 0.0 ? 1.0 : -1.0) * whole[c];
          }
        }
        // s[3] is the texel's solid angle, signed by the outline's orientation: the mean is s / s[3].
        float* texel = cube.faces[size_t(face)].Texel(i, j);
        for (int c = 0; c < 3; ++c) texel[c] = float(s[c] / s[3]);
        texel[3] = 1.0f;
        if (solidAngles) (*solidAngles)[(size_t(face) * n + j) * n + i] = std::abs(s[3]);
      }
  });
}

}  // namespace probebake
