#pragma once
// Two scenes for the probe-accuracy tests that were not laid out for the tool: an open city block
// and a furnished flat lit through a window and a doorway. Both are generated from a fixed seed
// (sizes, heights and albedos drawn at random), so every run bakes the same scene, and carry the
// probe positions the tests and tests/bench/probe_accuracy use.
#include <vector>

#include "probebake/scene/scene.h"

namespace probebake::testing {

// A 160 × 160 m ground (a 32 × 32 grid of quads, asphalt grey) and 36 buildings of one to three
// stacked blocks, 6–14 m wide and 3–24 m tall (most low), on a 7 × 7 lattice of 22 m plots whose
// middle 3 × 3 is a square and four more are open; albedos 0.15–0.7, slightly tinted, low annexes
// beside most. About 3,000 triangles.
Scene CityBlock();
// Probes in the open: over the square and the streets, at 1.5–10 m.
std::vector<Vec3> CityProbes();

// A 7 × 2.8 × 5 m room (x ∈ [0, 7], y ∈ [0, 2.8], z ∈ [0, 5]) of 0.2 m thick walls: a 4 × 1.9 m
// unglazed opening in the +Z wall, a 1 × 2.1 m open doorway in the −X wall, a partition making
// an alcove, a sofa, table, shelves, bed and wardrobe; outside, a large ground and a neighbouring
// building across the yard. The sky reaches the room only through the two openings.
Scene WindowedFlat();
// Probes inside the room, away from the furniture.
std::vector<Vec3> FlatProbes();

}  // namespace probebake::testing
