#pragma once
// The inputs the kernel benchmarks share.
#include "probebake/sphere/env_map.h"

namespace probebake {

// A noisy 1024×512 lat-long with a small very bright "sun": what real HDRIs look like to a filter.
EnvMap SyntheticSky();

}  // namespace probebake
