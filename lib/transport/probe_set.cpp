#include "probebake/transport/probe_set.h"

#include <cmath>

namespace probebake {

ProbeSet ProbeSet::Grid(const Vec3& min, const Vec3& max, const std::array<int, 3>& counts) {
  ProbeSet s;
  s.kind = Kind::Grid;
  s.min = min;
  s.max = max;
  s.counts = counts;
  return s;
}

ProbeSet ProbeSet::GridWithSpacing(const Vec3& min, const Vec3& max, double spacing) {
  std::array<int, 3> n;
  for (int a = 0; a < 3; ++a) n[a] = 1 + int(std::ceil((max[a] - min[a]) / spacing - 1e-9));
  return Grid(min, max, n);
}

ProbeSet ProbeSet::Points(std::vector<Vec3> points) {
  ProbeSet s;
  s.kind = Kind::Points;
  s.points = std::move(points);
  return s;
}

size_t ProbeSet::Count() const { return kind == Kind::Points ? points.size() : size_t(counts[0]) * counts[1] * counts[2]; }

Vec3 ProbeSet::Position(size_t index) const {
  if (kind == Kind::Points) return points[index];
  const size_t i = index % counts[0], j = (index / counts[0]) % counts[1], k = index / (size_t(counts[0]) * counts[1]);
  const size_t ijk[3] = {i, j, k};
  Vec3 p;
  for (int a = 0; a < 3; ++a) p[a] = counts[a] == 1 ? 0.5 * (min[a] + max[a]) : min[a] + double(ijk[a]) * (max[a] - min[a]) / (counts[a] - 1);
  return p;
}

Vec3 ProbeSet::Spacing() const {
  Vec3 s{0, 0, 0};
  if (kind == Kind::Grid)
    for (int a = 0; a < 3; ++a) s[a] = counts[a] > 1 ? (max[a] - min[a]) / (counts[a] - 1) : 0.0;
  return s;
}

std::vector<size_t> ProbeSet::Neighbours(size_t index) const {
  std::vector<size_t> out;
  if (kind == Kind::Points) return out;
  const long i = long(index % counts[0]), j = long((index / counts[0]) % counts[1]), k = long(index / (size_t(counts[0]) * counts[1]));
  const long c[3] = {i, j, k};
  for (int a = 0; a < 3; ++a)
    for (int s : {-1, 1}) {
      long n[3] = {c[0], c[1], c[2]};
      n[a] += s;
      if (n[a] < 0 || n[a] >= counts[a]) continue;
      out.push_back(size_t(n[0] + counts[0] * (n[1] + counts[1] * n[2])));
    }
  return out;
}

}  // namespace probebake
