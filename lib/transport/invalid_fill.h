#pragma once
// What an invalid probe (one inside geometry) holds instead of its own bake: the mean of its valid
// (or already filled) neighbours, sweeping until nothing changes, so a hole in a lattice fills from
// its rim inwards; a probe still empty after that takes the nearest valid candidate. Shared by the
// probe sets' grids and point lists (probe_bake) and the adaptive sets' bricks (adaptive_placement).
#include <cstddef>
#include <functional>
#include <vector>

#include "probebake/transport/probe_bake.h"

namespace probebake {

// Calls visit on each lattice neighbour of probes[k], in a fixed order (the sums are in that order).
using ProbeNeighbours = std::function<void(size_t k, const std::function<void(const BakedProbe&)>& visit)>;
// Calls visit on each probe the nearest-valid fallback may copy from.
using ProbeCandidates = std::function<void(const std::function<void(const BakedProbe&)>& visit)>;

// neighbours may be empty (a point list has no lattice): then only the nearest-valid step runs.
void FillInvalidProbes(std::vector<BakedProbe>& probes, const ProbeNeighbours& neighbours, const ProbeCandidates& candidates);

}  // namespace probebake
