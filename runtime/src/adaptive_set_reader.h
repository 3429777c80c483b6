#pragma once
// Reading an adaptive set's entry of the probe file (probebake-probes(5)), strictly: every field
// checked, every cell's brick within the set, the bricks tiling exactly the set's `count` probes.
#include <string>

#include "json.h"
#include "probebake/runtime/adaptive_set.h"

namespace probebake::runtime {

// `v` is the set's object, `field` its path ("sets[2]") and `file` the JSON's name, for errors.
AdaptiveIndirection ReadAdaptiveIndirection(const JsonValue& v, const std::string& field, const std::string& file, size_t count);

}  // namespace probebake::runtime
