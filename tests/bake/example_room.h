#pragma once
// The example scene of examples/room.gltf, built in code (the test that checks the file is up
// to date rewrites it with PROBEBAKE_WRITE_EXAMPLE=1).
#include "probebake/scene/scene.h"

namespace probebake::testing {

// A 4 × 3 × 5 m room (x ∈ [−2, 2], y ∈ [0, 3], z ∈ [−2.5, 2.5]) with a red wall at −X, a green
// wall at +Z, a 1.6 × 1.2 m window in the +X wall, two grey blocks, a warm ceiling lamp panel
// and a spot light over the taller block.
Scene ExampleRoom();

}  // namespace probebake::testing
