#include "probebake/sh/extrema.h"

#include <algorithm>
#include <functional>
#include <vector>

namespace probebake {
namespace {

constexpr int kGridPoints = 2048;

struct Grid {
  std::vector<Vec3> directions;
  std::vector<std::array<double, kMaxShCoeffs>> basis;  // Y_0..15 at each direction
};

const Grid& FibonacciGrid() {
  static const Grid grid = [] {
    Grid g;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < kGridPoints; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / kGridPoints, r = std::sqrt(1.0 - z * z);
      g.directions.push_back({r * std::cos(golden * k), r * std::sin(golden * k), z});
      EvalShBasis(g.directions.back(), kMaxShCoeffs, g.basis.emplace_back().data());
    }
    return g;
  }();
  return grid;
}

// Largest value of f on the sphere near `start`, by gradient ascent in the tangent plane with a
// step that halves whenever it fails to improve.
Vec3 Climb(const std::function<double(const Vec3&)>& f, Vec3 d) {
  // From a grid point (spacing ~0.08 rad) a step of 1e-7 rad leaves the value within
  // curvature × 1e-14 of the extremum; 200 steps are never reached in practice.
  double value = f(d), step = 0.05;
  for (int it = 0; it < 200 && step > 1e-7; ++it) {
    // Numerical gradient in two tangent directions.
    const Vec3 helper = std::abs(d.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    const Vec3 t1 = glm::normalize(glm::cross(d, helper)), t2 = glm::cross(d, t1);
    const double e = 1e-6;
    const Vec3 g =
        t1 * (f(glm::normalize(d + e * t1)) - f(glm::normalize(d - e * t1))) + t2 * (f(glm::normalize(d + e * t2)) - f(glm::normalize(d - e * t2)));
    const double len = glm::length(g);
    if (len == 0.0) break;
    const Vec3 next = glm::normalize(d + step * g / len);
    const double v = f(next);
    if (v > value) {
      d = next;
      value = v;
      step *= 1.5;
    } else {
      step *= 0.5;
    }
  }
  return d;
}

}  // namespace

ShExtrema FindShExtrema(const ShCoeffs& sh) {
  const Grid& grid = FibonacciGrid();
  const auto& basis = grid.basis;
  const auto& dirs = grid.directions;
  auto channel = [&](int k, int ch) {
    double v = 0;
    for (int i = 0; i < sh.count; ++i) v += sh.c[i][ch] * basis[k][i];
    return v;
  };
  // The best few grid points of each objective, refined.
  struct Seed {
    double value;
    int k, ch;
  };
  std::vector<Seed> lows, highs;
  for (int k = 0; k < kGridPoints; ++k) {
    const double r = channel(k, 0), g = channel(k, 1), b = channel(k, 2);
    for (int ch = 0; ch < 3; ++ch) lows.push_back({ch == 0 ? r : ch == 1 ? g : b, k, ch});
    highs.push_back({0.2126 * r + 0.7152 * g + 0.0722 * b, k, -1});
  }
  const size_t seeds = 4;
  std::partial_sort(lows.begin(), lows.begin() + seeds, lows.end(), [](auto& a, auto& b) { return a.value < b.value; });
  std::partial_sort(highs.begin(), highs.begin() + seeds, highs.end(), [](auto& a, auto& b) { return a.value > b.value; });

  ShExtrema out;
  out.minimum = INFINITY;
  out.peak = -INFINITY;
  for (size_t s = 0; s < seeds; ++s) {
    const int ch = lows[s].ch;
    auto negated = [&](const Vec3& d) { return -EvaluateSh(sh, d)[ch]; };
    const Vec3 d = Climb(negated, dirs[lows[s].k]);
    const double v = std::min(-negated(d), lows[s].value);
    if (v < out.minimum) {
      out.minimum = v;
      out.minimumAt = d;
    }
    auto luminance = [&](const Vec3& dir) {
      const ShRgb c = EvaluateSh(sh, dir);
      return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    };
    const Vec3 p = Climb(luminance, dirs[highs[s].k]);
    const double pv = std::max(luminance(p), highs[s].value);
    if (pv > out.peak) {
      out.peak = pv;
      out.peakAt = p;
    }
  }
  return out;
}

}  // namespace probebake
