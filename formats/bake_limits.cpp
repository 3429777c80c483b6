#include "probebake/formats/bake_limits.h"

#include <cmath>
#include <cstdio>

#include "probebake/core/error.h"

namespace probebake {
namespace {

std::string NumberText(double v) {
  char buf[32];
  if (v == std::floor(v) && std::abs(v) <= 1e8) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool WithinLimit(double value, const SettingLimit& limit) { return value >= limit.lo && value <= limit.hi; }

std::string LimitText(const SettingLimit& limit) { return "must be between " + NumberText(limit.lo) + " and " + NumberText(limit.hi); }

void CheckPosition(const Vec3& p, const std::string& what) {
  for (int a = 0; a < 3; ++a)
    if (!WithinLimit(p[a], limits::kCoordinate))
      throw UsageError(what + ": coordinate " + std::string(1, "xyz"[a]) + " = " + NumberText(p[a]) +
                       " is not a finite number between -1e18 and 1e18 (metres)");
}

}  // namespace probebake
