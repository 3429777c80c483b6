#pragma once
// `--points "x,y,z;x,y,z"`: the probe positions of a point-list set, in metres.
#include <string>
#include <vector>

#include "probebake/core/math.h"

namespace probebake::cli {

// Throws UsageError naming --points and what is wrong (not three numbers, not finite or past
// limits::kCoordinate, no point at all).
std::vector<Vec3> ParsePointList(const std::string& text);

}  // namespace probebake::cli
