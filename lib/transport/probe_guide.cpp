#include "probebake/transport/probe_guide.h"

#include <algorithm>
#include <cstdlib>

#include "probebake/core/error.h"

namespace probebake {
namespace {
const bool kSecondMoment = std::getenv("PB_GUIDE_M1") == nullptr;
}

ProbeGuide::ProbeGuide(int pilotRays) {
  // rows × 2 rows ≈ pilotRays / 2 bins, at least 1 × 2.
  static const double perBin = std::getenv("PB_GUIDE_PERBIN") ? std::atof(std::getenv("PB_GUIDE_PERBIN")) : 2.0;
  rows_ = std::max(1, int(std::sqrt(std::max(1, pilotRays) / (2.0 * perBin))));
  columns_ = 2 * rows_;
  sum_.assign(size_t(rows_) * columns_, 0.0);
  count_.assign(sum_.size(), 0);
}

Vec2 ProbeGuide::DirectionToSquare(const Vec3& local) {
  double v = std::atan2(local.y, local.x) * (1.0 / kTwoPi);
  if (v < 0.0) v += 1.0;
  return {std::clamp(0.5 * (1.0 - local.z), 0.0, 1.0), v >= 1.0 ? 0.0 : v};
}

Vec3 ProbeGuide::SquareToDirection(const Vec2& uv) {
  const double z = 1.0 - 2.0 * uv.x, s = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = kTwoPi * uv.y;
  return {s * std::cos(phi), s * std::sin(phi), z};
}

int ProbeGuide::Bin(const Vec2& uv) const {
  const int r = std::min(rows_ - 1, int(uv.x * rows_)), c = std::min(columns_ - 1, int(uv.y * columns_));
  return r * columns_ + c;
}

void ProbeGuide::Record(const Vec3& local, double value) {
  const int b = Bin(DirectionToSquare(local));
  sum_[b] += kSecondMoment ? value * value : value;
  ++count_[b];
}

bool ProbeGuide::Build(double uniformShare) {
  PROBEBAKE_CHECK(uniformShare > 0.0 && uniformShare <= 1.0, "the guide's uniform share is in (0, 1]");
  double total = 0.0, recorded = 0.0;
  int seen = 0;
  for (size_t b = 0; b < sum_.size(); ++b) {
    recorded += sum_[b];
    seen += count_[b];
  }
  if (!(recorded > 0.0) || seen == 0) return false;
  auto size = [](double sum, int count) { return kSecondMoment ? std::sqrt(sum / count) : sum / count; };
  const double meanOfAll = size(recorded, seen);
  probability_.resize(sum_.size());
  for (size_t b = 0; b < sum_.size(); ++b) total += probability_[b] = count_[b] > 0 ? size(sum_[b], count_[b]) : meanOfAll;
  const double bins = double(sum_.size());
  for (double& p : probability_) p = uniformShare / bins + (1.0 - uniformShare) * p / total;
  rowCumulative_.assign(size_t(rows_) + 1, 0.0);
  columnCumulative_.assign(size_t(rows_) * (columns_ + 1), 0.0);
  for (int r = 0; r < rows_; ++r) {
    double row = 0.0;
    for (int c = 0; c < columns_; ++c) row += probability_[size_t(r) * columns_ + c];
    double* cumulative = &columnCumulative_[size_t(r) * (columns_ + 1)];
    for (int c = 0; c < columns_; ++c) cumulative[c + 1] = cumulative[c] + probability_[size_t(r) * columns_ + c] / row;
    cumulative[columns_] = 1.0;
    rowCumulative_[r + 1] = rowCumulative_[r] + row;
  }
  for (int r = 1; r <= rows_; ++r) rowCumulative_[r] /= rowCumulative_[rows_];
  rowCumulative_[rows_] = 1.0;
  return true;
}

ProbeGuide::Draw ProbeGuide::Warp(double u, double v) const {
  // The row whose share of the cumulative distribution holds u, then u's place inside it; the
  // same for v and the row's columns. Each step is linear inside its bin, so the point is uniform
  // inside the bin it lands in and its density is the bin's probability × B over the square.
  auto invert = [](const double* cumulative, int cells, double x, int& cell) {
    cell = int(std::upper_bound(cumulative + 1, cumulative + cells, x) - (cumulative + 1));
    const double width = cumulative[cell + 1] - cumulative[cell];
    return std::clamp(width > 0.0 ? (x - cumulative[cell]) / width : 0.5, 0.0, std::nextafter(1.0, 0.0));
  };
  int r = 0, c = 0;
  const double du = invert(rowCumulative_.data(), rows_, u, r);
  const double dv = invert(&columnCumulative_[size_t(r) * (columns_ + 1)], columns_, v, c);
  const Vec2 uv((r + du) / rows_, (c + dv) / columns_);
  return {SquareToDirection(uv), probability_[size_t(r) * columns_ + c] * double(probability_.size()) / kFourPi};
}

double ProbeGuide::Pdf(const Vec3& local) const { return probability_[Bin(DirectionToSquare(local))] * double(probability_.size()) / kFourPi; }

}  // namespace probebake
