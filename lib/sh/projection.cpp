#include "probebake/sh/projection.h"

#include <vector>

#include "probebake/core/error.h"
#include "probebake/sh/quadrature.h"
#include "probebake/sphere/disc.h"
#include "probebake/sphere/texel_loop.h"

namespace probebake {
namespace {

// Σ over one row of texels of L · Ω · Y_i, for a fixed coefficient count (so the inner loops
// unroll).
template <int N>
void ProjectRow(const EnvMap& map, const QuadratureWeights& omega, int face, int j, const std::vector<Vec2>& lonCosSin, double* out) {
  const int w = map.Width(), h = map.Height();
  const Image& image = map.faces[face];
  double acc[N][3] = {};
  double y[kMaxShCoeffs];
  const bool latlong = map.layout == Layout::LatLong;
  double sinTheta = 0, cosTheta = 0;
  if (latlong) {
    const double theta = kPi * (j + 0.5) / h;
    sinTheta = std::sin(theta);
    cosTheta = std::cos(theta);
  }
  const bool disc = IsDiscLayout(map.layout);
  for (int i = 0; i < w; ++i) {
    const double wt = latlong ? 1.0 : omega.At(face, i, j);
    if (wt == 0.0) continue;  // a disc texel wholly beyond the rim
    // Lat-long directions from per-column tables: (cos φ sin θ, cos θ, sin φ sin θ).
    Vec3 d;
    if (latlong) {
      d = {lonCosSin[i].x * sinTheta, cosTheta, lonCosSin[i].y * sinTheta};
    } else if (disc && !TexelInDomain(map.layout, w, h, i, j)) {
      // A rim texel whose centre lies beyond the rim still covers part of the disc: its direction
      // is that of the centre pulled just inside the rim.
      Vec2 ab = PixelToDisc(w, h, i + 0.5, j + 0.5);
      ab *= (1.0 - 0.5 / w) / glm::length(ab);
      const Vec2 px = DiscToPixel(w, h, ab);
      d = TexelPointToDirection(map.layout, w, h, {face, px.x, px.y});
    } else {
      d = TexelPointToDirection(map.layout, w, h, {face, i + 0.5, j + 0.5});
    }
    EvalShBasis(d, N, y);
    const float* t = image.Texel(i, j);
    const double r = wt * t[0], g = wt * t[1], b = wt * t[2];
    for (int k = 0; k < N; ++k) {
      acc[k][0] += r * y[k];
      acc[k][1] += g * y[k];
      acc[k][2] += b * y[k];
    }
  }
  // Every texel of a lat-long row has the same solid angle: applied once per row.
  const double rowOmega = latlong ? omega.At(face, 0, j) : 1.0;
  for (int k = 0; k < N; ++k)
    for (int ch = 0; ch < 3; ++ch) out[k * 3 + ch] = acc[k][ch] * rowOmega;
}

}  // namespace

ShCoeffs ProjectEnvMap(const EnvMap& map, int coeffs) {
  PROBEBAKE_CHECK(IsShCoeffCount(coeffs), "SH projection: coefficient count must be 4, 9 or 16");
  const int w = map.Width(), h = map.Height(), rows = h * map.FaceCount();
  const QuadratureWeights omega(map.layout, w, h);
  std::vector<Vec2> lonCosSin;
  if (map.layout == Layout::LatLong) {
    lonCosSin.resize(w);
    for (int i = 0; i < w; ++i) {
      const double phi = kTwoPi * ((i + 0.5) / w - 0.5);
      lonCosSin[i] = {std::cos(phi), std::sin(phi)};
    }
  }
  // One partial sum per row, added in row order afterwards: deterministic for any thread count.
  std::vector<double> partial(size_t(rows) * coeffs * 3, 0.0);
  ForEachMapRow(map.FaceCount(), h, [&](int face, int j) {
    double* out = &partial[(size_t(face) * h + j) * coeffs * 3];
    switch (coeffs) {
      case 4: ProjectRow<4>(map, omega, face, j, lonCosSin, out); break;
      case 9: ProjectRow<9>(map, omega, face, j, lonCosSin, out); break;
      default: ProjectRow<16>(map, omega, face, j, lonCosSin, out); break;
    }
  });
  ShCoeffs sh;
  sh.count = coeffs;
  for (int row = 0; row < rows; ++row)
    for (int k = 0; k < coeffs; ++k)
      for (int ch = 0; ch < 3; ++ch) sh.c[k][ch] += partial[(size_t(row) * coeffs + k) * 3 + ch];
  return sh;
}

}  // namespace probebake
