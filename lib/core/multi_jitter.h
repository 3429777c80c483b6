#pragma once
// Correlated multi-jittered points in the unit square (Kensler 2013, "Correlated Multi-Jittered
// Sampling", Pixar Technical Memo 13-01, its listing for any count N): N points, one in each of N
// strata of y and at most one in each of m · n strata of x (m = ⌊√N⌋, n = ⌈N / m⌉), and where
// N = m · n (every square count) one in each cell of the m × n grid too. A jittered grid (one
// uniform point a cell) is stratified in 2-D only: an edge along an axis crosses a column of √N
// independent points, where here it crosses the stratum of one. The column and row shuffles and the jitter come from `rng`,
// so every user of its own stream gets its own pattern (the same for any thread count).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "probebake/core/math.h"
#include "probebake/core/random.h"

namespace probebake {

class MultiJitter {
 public:
  MultiJitter(int count, Rng& rng) : count_(count), m_(std::max(1, int(std::sqrt(double(count))))), n_((count + m_ - 1) / m_) {
    column_ = Shuffled(m_, rng);
    row_ = Shuffled(n_, rng);
  }
  // Point s of the count (0 ≤ s < count), in [0, 1)²; two draws of the stream each.
  Vec2 Point(int s, Rng& rng) const {
    const int col = s % m_, row = s / m_;
    const double jx = rng.Uniform(), jy = rng.Uniform();
    // x: coarse column column_[col], fine stratum row_[row] of its n; y: stratum s of the count
    // (coarse row s / m, fine s % m). Unique (column, row) and unique s give the 2-D and both
    // 1-D stratifications; the shuffles keep each coordinate uniform where N is not m · n.
    return {(column_[size_t(col)] + (row_[size_t(row)] + jx) / n_) / m_, (s + jy) / count_};
  }

 private:
  // A uniform permutation of 0 … k−1 (Fisher–Yates; a draw scaled to i + 1 values, whose bias
  // of at most k / 2³² is far below any sample's weight).
  static std::vector<int> Shuffled(int k, Rng& rng) {
    std::vector<int> p(static_cast<size_t>(k));
    std::iota(p.begin(), p.end(), 0);
    for (int i = k - 1; i > 0; --i) std::swap(p[size_t(i)], p[size_t((uint64_t(rng.Next()) * uint64_t(i + 1)) >> 32u)]);
    return p;
  }

  int count_, m_, n_;
  std::vector<int> column_, row_;
};

}  // namespace probebake
