#pragma once
// A set of probe positions: an axis-aligned grid (CONVENTIONS.md "Probe grids": probe (i, j, k)
// at min + (i, j, k)·(max − min)/(n − 1), a count of 1 at the centre; i fastest, then j, then k)
// or an explicit list of points.
#include <array>
#include <string>
#include <vector>

#include "probebake/core/math.h"

namespace probebake {

struct ProbeSet {
  enum class Kind { Grid, Points } kind = Kind::Points;
  std::string name;
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  std::array<int, 3> counts{1, 1, 1};
  std::vector<Vec3> points;
  // A grid placed adaptively (transport/adaptive_placement.h) when adaptiveError > 0: the target, and
  // the smallest spacing it may refine to (0: two levels below the grid).
  double adaptiveError = 0, adaptiveMinSpacing = 0;

  static ProbeSet Grid(const Vec3& min, const Vec3& max, const std::array<int, 3>& counts);
  // A grid with at most `spacing` between neighbours (at least 1 probe per axis).
  static ProbeSet GridWithSpacing(const Vec3& min, const Vec3& max, double spacing);
  static ProbeSet Points(std::vector<Vec3> points);

  size_t Count() const;
  Vec3 Position(size_t index) const;
  // Distance between neighbours along each axis (0 for an axis with one probe or a point list).
  Vec3 Spacing() const;
  // Grid neighbours (±1 along each axis) of a probe; none for a point list.
  std::vector<size_t> Neighbours(size_t index) const;
};

}  // namespace probebake
