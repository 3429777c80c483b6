#pragma once
// A cache of the light that reaches the scene's surfaces where the probes look, shared by every
// probe of a bake (final gathering). A probe ray's first hit x takes
//   H(x) = Le(x) + ρ/π [E_direct,lights+peaks(x) + E_cache(cell of x)],
// the direct light of the punctual lights and the sky's peaks by next-event estimation at x
// itself (sharp shadows), and the rest, the sky outside its peaks, the emissive surfaces and the
// light of other surfaces (up to bounces − 1 more reflections), from the cache: E_cache of a
// cell is gathered once by `gatherRays` paths, cosine-stratified, each from one of the probe
// rays' own hits in the cell (picked evenly over them), with an emitter draw each combined with
// their hits by the power heuristic. So E_cache is the mean irradiance over the points where
// the probes' rays land in the cell, and each probe's bounce noise becomes one well-converged
// estimate that every probe seeing the cell shares. (Emitters drawn at x alone, without the
// bounce to weigh them against, gave a furnace's first bounce 5% low at 4096 rays and 23% high
// at 16,384: the draws near a box's edges have no finite variance.)
//
// Cells are world-space cubes on the surfaces (one per dominant axis of the facing normal), a
// power of two in size. A hit's finest cell is near kCellAngle × its distance from the probe
// across; cells are made level by level from the finest up, wherever enough probe rays land in
// one to pay for its gathers: a cell gathers gatherRays paths per kLandingsPerGatherUnit probe
// rays that land in it (at least kMinGathers; the split of a budget over cells that minimises the
// probes' summed variance), and the rays of a sparser cell move to its parent, up to
// kCoarserLevels levels up; a ray with no cell even there is traced as a path. So where many
// probes see the same surfaces (a grid in a room) a cell is shared by many probes and costs far
// fewer paths than it replaces; where few probes look, cells are coarse or give way to paths.
//
// The probes' first hits are traced once, here, for every probe of the bake (in every shard:
// the cells and their gather points depend on all of them), and the shard's own probes are shaded
// from them (ShadeProbeRays) without tracing them again. Cells are gathered in a fixed order with
// streams seeded by the cell's key, and only those a shard's probes use: the same bytes for any
// thread count and any shard. A probe baked at another position (relocated) or with more rays
// (a noise target) is traced as paths, as without the cache.
//
// Its bias is the irradiance's change within a cell between where one probe's rays land and where
// all probes' rays do (sky through an opening, contact shadows); tests/bench/probe_accuracy
// measures it against the plain path tracer. Its noise, per cell the variance of the mean over
// its gathers, enters the probe's noise estimate (CacheVariance).
#include <span>
#include <vector>

#include "transport/integrator.h"
#include "transport/probe_set.h"
#include "core/shard.h"

namespace probebake {

class SurfaceCache {
 public:
  static constexpr double kCellAngle = 0.25;
  static constexpr int kCoarserLevels = 3;
  static constexpr double kLandingsPerGatherUnit = 128.0;
  static constexpr int kMinGathers = 8;
  // Shadow rays toward the sky's peaks per cached first hit, their draws stratified over all the
  // probe's cached hits (a golden-ratio sequence in the order of its rays).
  static constexpr int kPeakDraws = 1;

  // Empty when the world has no bounces (a first hit then shows only its emission) or
  // gatherRays is 0. gatherRays: paths gathered per kLandingsPerGatherUnit probe rays in a cell. probeRays rays per probe, drawn as the probe bake draws them (ProbeDirections
  // from StreamSeed(seed, probe, 0x5eed)); probes are numbered in the bake's global order.
  SurfaceCache(const BakeWorld& world, const std::vector<ProbeSet>& sets, int probeRays, int gatherRays, uint64_t seed, const Shard& shard);
  bool Empty() const { return cells_.empty(); }
  size_t Cells() const { return cells_.size(); }
  uint64_t RaysCast() const { return cast_; }
  // Whether ShadeProbeRays can shade probe `probe` (one of the shard's, at its set's position,
  // with the probe ray count the cache was made for).
  bool Holds(uint64_t probe, int rays) const;

  // The probe's rays, each result as TraceProbeRays gives it (radiance, escape, back face, rays
  // cast), a first hit in a cell shaded as above from the hit traced when the cache was made, and
  // the others traced as paths. cellOf[k] is the cell ray k took (−1: none), cellWeight[k] the
  // luminance of its ρ/π, for CacheVariance. `peakRng` draws the peak draws' stratification.
  void ShadeProbeRays(const BakeWorld& world, uint64_t probe, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs,
                      Rng& peakRng, std::span<ProbeRayResult> results, std::vector<int32_t>& cellOf, std::vector<double>& cellWeight) const;
  // The variance the cache's noise adds to Σ_k w_k lum(H_k) over the rays that took a cell.
  double CacheVariance(const std::vector<int32_t>& cellOf, const std::vector<double>& cellWeight, double rayWeight) const;

  struct Key {
    int32_t level, face;
    int64_t x, y, z;
  };
  static int32_t LevelOf(double distance);
  static Key KeyOf(const Vec3& position, const Vec3& facingNormal, int32_t level);
  static uint64_t Hash(const Key& key);

 private:
  struct Cell {
    Vec3 irradiance{0, 0, 0};
    double variance = 0;  // of the mean of the luminance of the gathered irradiance
  };
  // A held probe's first hits, as traced here, and the cell each took (−1: none).
  struct ProbeHits {
    uint64_t probe;
    std::vector<RayHit> hits;
    std::vector<int32_t> cellOf;
  };
  std::vector<Cell> cells_;
  std::vector<ProbeHits> probes_;  // the shard's probes, in the bake's order
  int probeRays_ = 0;
  uint64_t cast_ = 0;
};

}  // namespace probebake
