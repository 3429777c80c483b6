#pragma once
// Environment's private half, not installed: the prefetch of the alias table entry a draw will
// read, inline for the integrator's per-ray loop, with a GCC / Clang builtin.
#include <algorithm>

#include "probebake/transport/environment.h"

namespace probebake {

inline void Environment::Prefetch(double u) const {
  if (u < peakShare_ || alias_.empty()) return;
  if (peakShare_ > 0.0) u = (u - peakShare_) / (1.0 - peakShare_);
  __builtin_prefetch(&alias_[std::min(alias_.size() - 1, size_t(u * double(alias_.size())))]);
}

}  // namespace probebake
