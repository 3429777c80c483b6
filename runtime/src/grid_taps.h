#pragma once
// The interpolation rule of a probe grid, shared by the probe file and its 3-D textures
// (probe_file.h): p clamped into the box, the 8 probes around it with trilinear weights, invalid
// probes weighted out and the rest renormalised, the plain weights where none of them is valid.
#include <array>
#include <functional>

#include "probebake/runtime/probe_file.h"

namespace probebake::runtime {

struct GridTap {
  int i = 0, j = 0, k = 0;
  double weight = 0;  // final: sums to 1 over the 8 taps
};

std::array<GridTap, 8> GridTaps(const ProbeSetInfo& grid, const Vec3& p, const std::function<bool(int i, int j, int k)>& valid);

}  // namespace probebake::runtime
