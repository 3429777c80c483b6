#pragma once
// Baking probe sets: for each probe, N rays in a spherical Fibonacci set turned by a random
// rotation drawn from the probe's own stream (so every probe samples differently, and results are
// bit-identical for any thread count). The sky the probe sees directly is not point-sampled: the
// probe starts from the sky's exact SH projection (Environment::Projection), split into the
// peaks' part P[S^peak] and the rest's P[S°], and its rays estimate only what geometry changes
// (probe_bake.cpp derives it):
//   L_i = α P_i[S°] + Σ_k (V_k − α) S̄°(d_k) Y_i(d_k) 4π/N + Σ_{k hit} H_k Y_i(d_k) 4π/N
//       + β P_i[S^peak] + Σ_j (V_j − β) S(e_j) Y_i(e_j) / (M q(e_j)),
// V_k = 1 where ray k escaped, H_k the radiance the path tracer brings back from its hit (its
// sky sample and bounce there from FirstHitLattice, below, shared out along the rays; or,
// with cacheRays > 0, the hit's emission and direct light plus the shared surface cache's
// light, surface_cache.h), S̄° the
// rest of the sky averaged over cells finer than a ray's (Environment::MeanOutsidePeaks), e_j
// M = N/4 shadow rays drawn over the peaks alone with density q, α and β the fractions of rays
// and of peak draws that were clear. A probe with a clear view of the sky (α = β = 1) is the map's
// own projection at any ray count; a closed room gets the plain sum of its rays. Then the
// direct light of every punctual light the probe sees, as a delta in the light's direction
// (punctual lights are invisible to rays). A probe whose rays hit back faces more often than the
// threshold is inside geometry: with `relocate` it moves to the nearest point within half a grid
// cell (a 5×5×5 lattice of candidates, tested by 64 rays each) that is valid; otherwise, or when
// none is, it is invalid and takes the mean of its valid grid neighbours (the nearest valid probe
// for a point list).
#include <atomic>
#include <functional>
#include <vector>

#include "probebake/transport/integrator.h"
#include "probebake/transport/probe_set.h"
#include "probebake/core/shard.h"
#include "probebake/sh/coeffs.h"
#include "probebake/sh/window.h"

namespace probebake {

struct ProbeBakeSettings {
  int rays = 1024;
  int coeffs = 9;
  uint64_t seed = 1;
  double backFaceThreshold = 0.25;
  bool relocate = false;
  ShWindow window = ShWindow::None;
  // An error target instead of a fixed count: a probe whose noise estimate is above it is baked
  // again with twice the rays (and peak draws), up to maxRays (0: no target); those still above
  // it are counted in ProbeBakeResult.
  double noiseTarget = 0.0;
  int maxRays = 0;  // 0: 16 × rays
  // Paths gathered per cell of the shared surface cache (surface_cache.h) that gives the light a
  // probe ray's first hit receives from the sky outside its peaks and from other surfaces; 0 (the
  // default): no cache, every probe ray a path of its own. Off by default because it costs more
  // than it saves where many probes see many small cells (the example room: 4× the time at 16).
  int cacheRays = 0;
};

struct BakedProbe {
  Vec3 position, requested;
  bool valid = true;
  bool relocated = false;
  bool filled = false;  // invalid, coefficients taken from neighbours
  double backFaceFraction = 0;
  // The Scene source (mesh and node) of more than half its first hits on back faces, if one is;
  // −1 otherwise: what to name when it is inside geometry.
  int32_t backFaceSource = -1;
  // Relative standard error of L_0's luminance: the spread of the estimate over 4 interleaved
  // groups of the rays (every fourth point along the spiral) and of the peaks' draws (every
  // fourth stratum), the part the directions alone fix counted at 8/√N of it, at least 1/3 (probe_bake.cpp);
  // under a noise target, pooled with the estimates of the two bakes before the last.
  double noise = 0;
  int rays = 0;       // rays it was baked with (more than the setting under a noise target)
  uint64_t cast = 0;  // rays traced for it, relocation tests and shadow rays included (0: not baked)
  ShCoeffs sh;
};

struct ProbeBakeResult {
  std::vector<std::vector<BakedProbe>> sets;
  uint64_t rays = 0;
  size_t cacheCells = 0;   // cells of the surface cache gathered
  uint64_t cacheRays = 0;  // rays the cache cast (in `rays` too)
  // Under a noise target: the valid probes still above it at maxRays, and the largest noise of any
  // valid probe (0 without a target).
  size_t missedNoiseTarget = 0;
  double worstNoise = 0;
};

// `onProbeDone` is called after each probe from the worker threads (for progress).
// BakeProbes = BakeProbeShard of the whole bake, then FinishProbeBake.
ProbeBakeResult BakeProbes(const BakeWorld& world, const std::vector<ProbeSet>& sets, const ProbeBakeSettings& settings,
                           const std::function<void(uint64_t rays)>& onProbeDone = {});

// The probes of one shard (`probes --shard K/N`): probe t of the bake's global order (sets in
// order, each in its own order) when shard.Holds(t), each from its own random streams, so exactly
// as the whole bake bakes it; the others stay default (cast 0). Nothing that needs neighbours is
// done: the result is what FinishProbeBake takes, once every shard's probes are in one result.
ProbeBakeResult BakeProbeShard(const BakeWorld& world, const std::vector<ProbeSet>& sets, const ProbeBakeSettings& settings, const Shard& shard,
                               const std::function<void(uint64_t rays)>& onProbeDone = {});

// The steps after every probe is baked: invalid probes filled from their neighbours, the rays
// cast summed, and the noise target's tallies.
void FinishProbeBake(const std::vector<ProbeSet>& sets, const ProbeBakeSettings& settings, ProbeBakeResult& result);

// The probe-ray directions of one probe: N points of a spherical Fibonacci set, turned by a
// random rotation from `rng`, in the order of a curve over the sphere (so that neighbours in the
// list are neighbours on the sphere); spiralIndex[k] is direction k's index along the spiral.
struct ProbeDirectionSet {
  std::vector<Vec3> directions;
  std::vector<uint32_t> spiralIndex;
};
ProbeDirectionSet ProbeDirections(int n, Rng& rng);

// The numbers of a probe's rays' first hits (their sky draws' table entries and their bounces,
// integrator.h), ray k of ProbeDirections' list taking entry k: a lattice along the directions'
// curve, shifted at random for each probe (Cranley and Patterson 1976), frac(s + k α) with
// α = (1/g, 1/g², 1/g³) and g the real root of x⁴ = x + 1 (Roberts' R3 sequence, whose
// consecutive points are evenly spread in every projection). Each path's numbers are uniform, so
// the estimate stays unbiased; but rays next to each other on the sphere, whose first hits lie
// near each other, no longer draw their sky samples and bounce independently: together they cover
// the map's table and the hemisphere evenly. The shift comes from the probe's stream 0x1a77.
std::vector<FirstHitUniforms> FirstHitLattice(int n, uint64_t seed, uint64_t probeId);

}  // namespace probebake
