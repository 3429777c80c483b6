#pragma once
// A cache of the light that reaches the scene's surfaces where the probes look, shared by every
// probe of a bake (final gathering). A probe ray's first hit x takes
//   H(x) = Le(x) + ρ/π [E_direct,lights+peaks(x) + E_cache(cell of x)],
// the direct light of the punctual lights and the sky's peaks by next-event estimation at x
// itself (sharp shadows), and the rest, the sky outside its peaks, the emissive surfaces and the
// light of other surfaces (up to bounces − 1 more reflections), from the cache: E_cache of a
// cell is gathered once at a point of it by `gatherRays` paths, cosine-distributed, with an
// emitter draw each combined with their hits by the power heuristic, so each probe's bounce
// noise becomes one well-converged estimate that every probe seeing the cell shares. (Emitters
// drawn at x alone, without the bounce to weigh them against, gave a furnace's first bounce
// 5% low at 4096 rays and 23% high at 16,384: the draws near a box's edges have no finite
// variance.)
//
// Cells are cubes on the surfaces (one per dominant axis of the facing normal), of a size that
// grows with the distance from the probe, a power of two near kCellAngle × the hit distance, so a
// cell covers a few of a probe's rays wherever it looks. The cells are those that the probes'
// rays of the setting's count hit, each gathered at the hit closest to its centre, with streams
// seeded by the cell's key: the cache is the same for any thread count and for any shard (every
// shard finds the cells of every probe; it gathers only those its own probes hit). A ray that
// hits a cell not in the cache (a relocated probe, more rays under a noise target) is traced as
// a path, as without the cache.
//
// Its bias is the irradiance's change within a cell (sky through an opening, contact shadows);
// tests/bench/probe_accuracy measures it against the plain path tracer. Its noise, per cell the
// variance of the mean over its gathers, enters the probe's noise estimate (CacheVariance).
#include <compare>
#include <span>
#include <vector>

#include "probebake/transport/integrator.h"
#include "probebake/transport/probe_set.h"
#include "probebake/core/shard.h"

namespace probebake {

class SurfaceCache {
 public:
  static constexpr double kCellAngle = 0.25;
  // Shadow rays toward the sky's peaks per cached first hit: with one, the room lit through an
  // opening under a studio's lamps kept 16% RMS error (median over its probes), with 8 6%.
  static constexpr int kPeakDraws = 4;

  // Empty when the world has no bounces (a first hit then shows only its emission) or
  // gatherRays is 0. probeRays rays per probe, seeded as the probe bake seeds them.
  SurfaceCache(const BakeWorld& world, const std::vector<ProbeSet>& sets, int probeRays, int gatherRays, uint64_t seed, const Shard& shard);
  bool Empty() const { return cells_.empty(); }
  size_t Cells() const { return cells_.size(); }
  uint64_t RaysCast() const { return cast_; }

  // TraceProbeRays with the cache: each result as that function's (radiance, escape, back face,
  // rays cast), a first hit in a cached cell shaded as above. cellOf[k] is the cell ray k took
  // (−1: none), cellWeight[k] the luminance of its ρ/π, for CacheVariance.
  void TraceProbeRays(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs,
                      std::span<ProbeRayResult> results, std::vector<int32_t>& cellOf, std::vector<double>& cellWeight) const;
  // The variance the cache's noise adds to Σ_k w_k lum(H_k) over the rays that took a cell.
  double CacheVariance(const std::vector<int32_t>& cellOf, const std::vector<double>& cellWeight, double rayWeight) const;

  struct Key {
    int32_t level, face;
    int64_t x, y, z;
    auto operator<=>(const Key&) const = default;  // NOLINT(modernize-use-nullptr): clang-tidy 14 misreads a defaulted <=>
  };
  static Key KeyOf(const Vec3& position, const Vec3& facingNormal, double distance);

 private:
  struct Cell {
    Key key;
    Vec3 irradiance{0, 0, 0};
    double variance = 0;  // of the mean of the luminance of the gathered irradiance
  };
  int32_t Find(const Key& key) const;
  std::vector<Cell> cells_;  // sorted by key
  uint64_t cast_ = 0;
};

}  // namespace probebake
