#include "probebake/transport/probe_bake.h"

#include <glm/mat3x3.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "probebake/transport/invalid_fill.h"
#include "probebake/transport/surface_cache.h"
#include "probebake/trace/ray_tracer_detail.h"
#include "probebake/core/error.h"
#include "probebake/sh/projection.h"
#include "probebake/sphere/latlong.h"
#include "probebake/sphere/octahedral.h"

namespace probebake {
namespace {

// A uniformly random rotation (Shoemake 1992: a unit quaternion from three uniforms).
glm::dmat3 RandomRotation(Rng& rng) {
  const double u1 = rng.Uniform(), u2 = rng.Uniform(), u3 = rng.Uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double x = a * std::sin(kTwoPi * u2), y = a * std::cos(kTwoPi * u2), z = b * std::sin(kTwoPi * u3), w = b * std::cos(kTwoPi * u3);
  return glm::dmat3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),   // column 0
                    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),   // column 1
                    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));  // column 2
}

double BackFaceFraction(const BakeWorld& world, const Vec3& p, int rays, Rng& rng, uint64_t& cast) {
  std::vector<RayQuery> queries;
  for (const Vec3& d : ProbeDirections(rays, rng).directions) queries.push_back({p, d, INFINITY});
  std::vector<RayHit> hits(queries.size());
  world.tracer->Intersect(queries, hits);
  cast += queries.size();
  int back = 0;
  for (size_t k = 0; k < hits.size(); ++k) back += hits[k].hit && glm::dot(world.tracer->GeometricNormal(hits[k]), queries[k].direction) > 0.0;
  return double(back) / rays;
}

struct ProbeTask {
  size_t set, index;
  uint64_t id;  // in the bake's global order: its random streams' id
};

// What the probe sees, L(d) = V(d) S(d) + (1 − V(d)) H(d) with V the visibility of the sky S and
// H the radiance of the surface a ray hits. The surfaces' part ∫ (1 − V) H Y dω is the rays'
// plain sum Σ_{k hit} H_k Y(d_k) 4π/N (H from the path tracer, integrator.h, which samples the
// sky by importance at each hit). The sky's part D = ∫ V S Y dω is split by direction into the
// sky's peaks (its texels brighter than kPeakContrast × its mean: a sun, a studio's lamps) and
// the rest S°, a partition fixed before any ray, D = D° + D^peak, and each is estimated with its
// exact projection as a control variate:
//
//   D° ≈ α P[S°] + Σ_k (V_k − α) S̄°(d_k) Y(d_k) 4π/N          over the N uniform rays,
//   D^peak ≈ β P[S^peak] + Σ_j (V_j − β) S(e_j) Y(e_j) / (M q(e_j))   over M = N/4 shadow rays,
//
// e_j drawn over the peaks alone with density q, stratified in their cumulative distribution
// (ordered along a Morton curve) so that each lamp gets its share of draws, spread over it. For
// fixed α and β the second line is unbiased (the draws have density q over the peaks, and
// P[S^peak] is the expectation of the sum it is weighed against). In the first, S̄° is the rest
// averaged over texels finer than a ray's cell (Environment::MeanOutsidePeaks, read bilinearly)
// rather than S° at a point: the detail below the cell size, which point samples alias, is left
// out of the sum, and its expectation is off by ∫ (V − α)(S̄° − S°) Y dω. That bias lives only
// where visibility changes within a texel of S̄° (elsewhere S̄° − S° averages out over a texel, and
// α P[S°] carries the blur's effect on the low bands) and vanishes as the texels shrink with N:
// the estimate is consistent. α = 1 (subtract the hidden sky from the exact projection) is
// exact for a clear view and poor in a room, where the hidden sky is nearly all of P[S] and its
// samples' small relative error becomes a large one of the little the probe sees through a
// window; α = 0 (the plain sum of the visible sky) is the reverse. If the samples' errors are
// independent per ray, the variance is (1 − α)² n_visible + α² n_hidden, least at α = the visible
// fraction: α is the fraction of rays that escaped and β the fraction of draws that did. So a
// probe with a clear view gives P[S] exactly at any ray count (α = β = 1: every term vanishes), a
// closed room the plain sum, and a sun is never hit or missed by chance: its draws see it or not.
// Taking α and β from the same rays biases the estimate by their covariance with the sums,
// O(1/N), far below the noise; it stays consistent (α, β converge, every sum to its integral).
struct SkyView {
  const Environment* sky;
  ShCoeffs rest, peaks;  // P[S°], P[S^peak]
  // S̄°, the rest averaged over texels of an eighth to a half of a ray's cell, for each ray
  // count baked: a lat-long read bilinearly, columns wrapping and rows clamped at the poles (a
  // look-up per ray, written out here: EnvSampler's took 110 ns, a twentieth of the bake).
  struct Mean {
    int rays = 0, width = 0, height = 0;
    std::vector<float> rgb;
    explicit Mean(int n, const EnvMap& map) : rays(n), width(map.Width()), height(map.Height()) {
      rgb.reserve(size_t(width) * height * 3);
      for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) rgb.insert(rgb.end(), map.faces[0].Texel(i, j), map.faces[0].Texel(i, j) + 3);
    }
    Vec3 At(const Vec3& mapDirection) const {
      const Vec2 uv = DirectionToLatLong(mapDirection);
      const double x = uv.x * width - 0.5, y = std::clamp(uv.y * height - 0.5, 0.0, height - 1.0);
      const double fx = std::floor(x), fy = std::floor(y);
      const double ax = x - fx, ay = y - fy;
      const int i0 = fx < 0 ? width - 1 : int(fx), i1 = i0 + 1 == width ? 0 : i0 + 1, j0 = int(fy), j1 = std::min(j0 + 1, height - 1);
      auto texel = [&](int i, int j) {
        const float* t = &rgb[(size_t(j) * width + i) * 3];
        return Vec3(t[0], t[1], t[2]);
      };
      return (1 - ay) * ((1 - ax) * texel(i0, j0) + ax * texel(i1, j0)) + ay * ((1 - ax) * texel(i0, j1) + ax * texel(i1, j1));
    }
  };
  std::vector<Mean> means;
  const Mean& MeanFor(int rays) const {
    for (const Mean& m : means)
      if (m.rays == rays) return m;
    throw Error("probe bake: no mean sky for " + std::to_string(rays) + " rays");
  }
};

// The sample variance of four estimates.
double SpreadOfFour(const double x[4]) {
  const double mean = (x[0] + x[1] + x[2] + x[3]) / 4.0;
  double v = 0;
  for (int g = 0; g < 4; ++g) v += (x[g] - mean) * (x[g] - mean) / 3.0;
  return v;
}

BakedProbe BakeOne(const BakeWorld& world, const SkyView& view, const SurfaceCache& cache, const ProbeSet& set, size_t index, uint64_t probeId,
                   const ProbeBakeSettings& settings, uint64_t& cast) {
  BakedProbe probe;
  probe.requested = probe.position = set.Position(index);
  const int n = settings.rays;
  const double weight = kFourPi / n;
  const Environment& sky = *view.sky;
  const int peakDraws = sky.HasPeaks() ? 4 * std::max(1, n / 16) : 0;
  const SkyView::Mean& meanSky = view.MeanFor(n);
  // Each estimate's terms are added to `sh` and, as L_0's luminance, to one of four interleaved
  // groups whose spread is the noise estimate.
  int32_t backFaceSource = -1;  // of the last gather: the majority of its back-face hits' sources
  double cacheVariance = 0;     // of the estimate of ∫ L dω's luminance, from the cache's cells
  double directionalL0[4] = {0, 0, 0, 0};
  auto gather = [&](const Vec3& at, ShCoeffs& sh, double groupL0[4], int& backFaces, double& skyL0) {
    ShAccumulator acc(settings.coeffs);
    auto lum = [](const Vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; };
    auto add = [&](const Vec3& d, const Vec3& radiance, double w, int group) {
      acc.Add(d, {radiance.x, radiance.y, radiance.z}, w);
      groupL0[group] += w * lum(radiance);
    };
    std::fill(directionalL0, directionalL0 + 4, 0.0);
    Rng dirRng(StreamSeed(settings.seed, probeId, 0x5eedull));
    const ProbeDirectionSet directionSet = ProbeDirections(n, dirRng);
    const std::vector<Vec3>& dirs = directionSet.directions;
    std::vector<Rng> rngs;
    rngs.reserve(n);
    const StreamSeeds pathSeeds(settings.seed, probeId);
    for (int k = 0; k < n; ++k) rngs.emplace_back(pathSeeds(uint64_t(k) + 1));
    std::vector<ProbeRayResult> results(n);
    if (cache.Empty()) {
      TraceProbeRays(world, at, dirs, rngs, results, FirstHitLattice(n, settings.seed, probeId));
    } else {
      std::vector<int32_t> cellOf;
      std::vector<double> cellWeight;
      cache.TraceProbeRays(world, at, dirs, rngs, results, cellOf, cellWeight);
      cacheVariance = cache.CacheVariance(cellOf, cellWeight, weight);
    }
    backFaces = 0;
    int escaped = 0;
    for (int k = 0; k < n; ++k) {
      cast += results[k].rays;
      backFaces += results[k].backFace;
      escaped += results[k].escaped;
    }
    backFaceSource = MajorityBackFaceSource(results);
    const double alpha = double(escaped) / n;
    // The mean sky is needed by every term when 0 < α < 1, by none otherwise (its look-up was a
    // tenth of the estimator's cost).
    const bool mixed = alpha > 0.0 && alpha < 1.0;
    for (int k = 0; k < n; ++k) {
      const ProbeRayResult& r = results[k];
      Vec3 rest(0, 0, 0);
      if (mixed) rest = meanSky.At(sky.MapFrame(dirs[k]));
      // Groups of every fourth point along the spiral: each a good set on its own, so their
      // spread measures the bounces' noise, not how finely one group covers the sphere (every
      // fourth point along the curve covers it coarser than the whole set does, and the estimate
      // came out at 1.75× the true error at 4096 rays, against 1.3× for these).
      const int group = int(directionSet.spiralIndex[k] % 4);
      if (r.escaped) {
        if (alpha < 1.0) add(dirs[k], (1.0 - alpha) * rest, weight, group);
        directionalL0[group] += weight * (1.0 - alpha) * lum(rest);
      } else {
        add(dirs[k], r.radiance - alpha * rest, weight, group);
        directionalL0[group] += weight * lum(r.firstEmission - alpha * rest);
      }
    }
    double beta = 0.0;
    if (peakDraws > 0) {
      Rng peakRng(StreamSeed(settings.seed, probeId, 0x9ea6ull));
      RayBatch shadows;
      std::vector<Environment::Sample> draws;
      for (int j = 0; j < peakDraws; ++j) {
        const double u = (j + peakRng.Uniform()) / peakDraws;
        const auto e = sky.DrawPeak(u, peakRng);
        draws.push_back(e ? *e : Environment::Sample{{0, 1, 0}, 0.0, {}});
        shadows.Add(at, draws.back().direction, INFINITY);
      }
      world.tracer->Occluded(shadows);
      cast += peakDraws;
      int clear = 0;
      for (int j = 0; j < peakDraws; ++j) clear += draws[j].pdf > 0.0 && !shadows.Blocked(j);
      beta = double(clear) / peakDraws;
      for (int j = 0; j < peakDraws; ++j) {
        if (!(draws[j].pdf > 0.0)) continue;
        const double v = shadows.Blocked(j) ? -beta : 1.0 - beta;
        if (v != 0.0) add(draws[j].direction, v * draws[j].radiance, 1.0 / (peakDraws * draws[j].pdf), j % 4);
      }
    }
    skyL0 = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double l0 = alpha * view.rest.c[0][c] + beta * view.peaks.c[0][c];
      skyL0 += (c == 0 ? 0.2126 : c == 1 ? 0.7152 : 0.0722) * l0 * 2.0 * std::sqrt(kPi);  // ∫ S dω = P_0 / Y_0
    }
    sh = acc.Sum();
    for (int i = 0; i < settings.coeffs; ++i)
      for (int c = 0; c < 3; ++c) sh.c[i][c] += alpha * view.rest.c[i][c] + beta * view.peaks.c[i][c];
  };
  ShCoeffs sh;
  double groups[4] = {0, 0, 0, 0};
  int backFaces = 0;
  double skyL0 = 0;  // the projections' part of the estimate of ∫ L dω (luminance)
  gather(probe.position, sh, groups, backFaces, skyL0);
  probe.backFaceFraction = double(backFaces) / n;
  if (probe.backFaceFraction > settings.backFaceThreshold) {
    probe.valid = false;
    const Vec3 half = 0.5 * set.Spacing();
    if (settings.relocate && (half.x > 0 || half.y > 0 || half.z > 0)) {
      // Candidates on a 5×5×5 lattice over ±half a cell, nearest first.
      std::vector<Vec3> offsets;
      for (int a = -2; a <= 2; ++a)
        for (int b = -2; b <= 2; ++b)
          for (int c = -2; c <= 2; ++c)
            if (a || b || c) offsets.push_back(0.5 * Vec3(a, b, c) * half);
      std::stable_sort(offsets.begin(), offsets.end(), [](const Vec3& x, const Vec3& y) { return glm::length(x) < glm::length(y); });
      for (const Vec3& o : offsets) {
        const Vec3 candidate = probe.position + o;
        Rng testRng(StreamSeed(settings.seed, probeId, 0xc0ffeeull));
        if (BackFaceFraction(world, candidate, 64, testRng, cast) <= settings.backFaceThreshold) {
          probe.position = candidate;
          probe.relocated = true;
          std::fill(groups, groups + 4, 0.0);
          gather(probe.position, sh, groups, backFaces, skyL0);
          probe.backFaceFraction = double(backFaces) / n;
          probe.valid = probe.backFaceFraction <= settings.backFaceThreshold;
          break;
        }
      }
    }
  }
  // Punctual lights the probe sees, as deltas: L_i += E · Y_i(ω_light).
  ShAccumulator deltas(settings.coeffs);
  for (const LightSource* light : world.lightSet->All()) {
    if (light->Kind() != LightKind::Delta || !light->SeenByProbes()) continue;
    Rng unused(0);  // a delta light draws nothing
    const LightSample a = light->Sample({probe.position}, unused);
    if (a.arrival.x <= 0 && a.arrival.y <= 0 && a.arrival.z <= 0) continue;
    ++cast;
    if (world.tracer->Occluded(probe.position, a.towardLight, 0.0, a.shadowDistance)) continue;
    deltas.Add(a.towardLight, {a.arrival.x, a.arrival.y, a.arrival.z}, 1.0);
  }
  for (int i = 0; i < settings.coeffs; ++i)
    for (int c = 0; c < 3; ++c) sh.c[i][c] += deltas.Sum().c[i][c];
  // Each group alone estimates L_0 as the projections' part + 4 × its terms, and their spread is
  // the standard error of the whole estimate if the groups are independent. They are not: they
  // interleave in one Fibonacci set and one lattice, whose union covers the sphere better than
  // each group alone, so the groups' errors partly cancel in the whole. The part of each group's
  // estimate that its directions alone fix (the sky's terms of its escaped rays, and the first
  // hits' emission less the mean sky there: no random number of a path enters it) is a
  // quasi-Monte Carlo estimate whose error falls faster than 1/√N once the set resolves the
  // edges of what the probe sees (a window's, a lamp's, the skyline), so its spread is counted at
  // 8/√N of itself, between 1/3 and 1 (all of it up to 64 rays, a third from 576); the rest (the
  // paths' light and the peaks' draws) at its spread. That share is measured, not derived: the
  // one that would make the estimate the true error came out at about 0.8 at 64 rays and 0.16–0.42
  // from 1024 (the example room under a sky colour and under its courtyard map, the city).
  // Against true errors (ProbeBake.NoiseEstimateTracksTheTrueError, tests/bench/probe_accuracy,
  // tests/bench/example_room_accuracy.sh) the plain spread was 1.55× the true error in the open
  // city and 1.5–1.8× in the example room from 1024 rays (1.0× in the room lit through an
  // opening, where the paths' part dominates); this is 0.9–1.2× in all of them, 1.1–1.35× at
  // 64–128 rays. Four independent groups (each its own rotation, lattice
  // and peak strata) made the plain spread honest but cost accuracy: the union of four
  // independent quarter sets covers the sphere worse than one set (the README has the figures).
  double directional[4], paths[4];
  for (int g = 0; g < 4; ++g) {
    directional[g] = 4.0 * directionalL0[g];
    paths[g] = skyL0 + 4.0 * (groups[g] - directionalL0[g]);
  }
  const double mean = (std::accumulate(directional, directional + 4, 0.0) + std::accumulate(paths, paths + 4, 0.0)) / 4.0;
  const double variance = SpreadOfFour(paths) + std::clamp(8.0 / std::sqrt(double(n)), 1.0 / 3.0, 1.0) * SpreadOfFour(directional);
  // The cache's error is shared by all the groups, so their spread misses it: added apart.
  probe.noise = mean > 0 ? std::sqrt(variance / 4.0 + cacheVariance) / mean : 0.0;
  probe.sh = settings.window == ShWindow::None ? sh : ApplyShWindow(sh, settings.window).sh;
  probe.rays = n;
  probe.backFaceSource = backFaceSource;
  return probe;
}

void FillInvalid(const ProbeSet& set, std::vector<BakedProbe>& probes) {
  // Grids fill from their lattice neighbours; point lists, and grid probes with no valid
  // neighbour, take the nearest valid probe of the set.
  ProbeNeighbours neighbours;
  if (set.kind == ProbeSet::Kind::Grid)
    neighbours = [&](size_t k, const std::function<void(const BakedProbe&)>& visit) {
      for (size_t nb : set.Neighbours(k)) visit(probes[nb]);
    };
  FillInvalidProbes(probes, neighbours, [&](const std::function<void(const BakedProbe&)>& visit) {
    for (const BakedProbe& q : probes) visit(q);
  });
}

}  // namespace

ProbeDirectionSet ProbeDirections(int n, Rng& rng) {
  const glm::dmat3 r = RandomRotation(rng);
  // The unturned set is the same for every probe of a bake: made once per thread and size (its
  // sines and cosines were a few percent of a bake; a bake uses a few sizes, such as the 64 rays
  // of a relocation test between probes' own), then turned for each probe.
  struct Unturned {
    std::vector<Vec3> directions;
    std::vector<uint32_t> spiralIndex;
  };
  thread_local std::vector<Unturned> sets;
  auto found = std::find_if(sets.begin(), sets.end(), [&](const Unturned& set) { return int(set.directions.size()) == n; });
  if (found == sets.end()) {
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    std::vector<std::pair<Vec3, uint32_t>> spiral(n);
    for (int k = 0; k < n; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / n, s = std::sqrt(std::max(0.0, 1.0 - z * z));
      spiral[k] = {Vec3(s * std::cos(golden * k), s * std::sin(golden * k), z), uint32_t(k)};
    }
    // Neighbours in the set near each other on the sphere (a Morton curve over the octahedral
    // map): a wave's packets then hold rays that hit near each other, and so do the shadow rays
    // from those hits, which then share their traversal.
    auto curve = [](const Vec3& d) {
      const Vec2 uv = DirectionToOctahedral(d);
      const uint32_t x = std::min(1023u, uint32_t(uv.x * 1024.0)), y = std::min(1023u, uint32_t(uv.y * 1024.0));
      uint32_t m = 0;
      for (int b = 0; b < 10; ++b) m |= ((x >> b) & 1u) << (2 * b) | ((y >> b) & 1u) << (2 * b + 1);
      return m;
    };
    std::stable_sort(spiral.begin(), spiral.end(), [&](const auto& a, const auto& b) { return curve(a.first) < curve(b.first); });
    Unturned& set = sets.emplace_back();
    for (const auto& [d, k] : spiral) {
      set.directions.push_back(d);
      set.spiralIndex.push_back(k);
    }
    found = sets.end() - 1;
  }
  ProbeDirectionSet out;
  out.directions.resize(n);
  for (int k = 0; k < n; ++k) out.directions[k] = r * found->directions[k];
  out.spiralIndex = found->spiralIndex;
  return out;
}

std::vector<FirstHitUniforms> FirstHitLattice(int n, uint64_t seed, uint64_t probeId) {
  constexpr double g = 1.2207440846057594754;
  constexpr double a0 = 1.0 / g, a1 = a0 / g, a2 = a1 / g;
  Rng rng(StreamSeed(seed, probeId, 0x1a77ull));
  const double s0 = rng.Uniform(), s1 = rng.Uniform(), s2 = rng.Uniform();
  auto frac = [](double x) { return x - std::floor(x); };
  std::vector<FirstHitUniforms> out(size_t(std::max(0, n)));
  for (int k = 0; k < n; ++k) out[size_t(k)] = {frac(s0 + k * a0), {frac(s1 + k * a1), frac(s2 + k * a2)}};
  return out;
}

ProbeBakeResult BakeProbeShard(const BakeWorld& given, const std::vector<ProbeSet>& sets, const ProbeBakeSettings& settings, const Shard& shard,
                               const std::function<void(uint64_t)>& onProbeDone) {
  BakeWorld world = given;
  const WorldLights lights(world);
  SkyView view{world.environment, world.environment->Projection(settings.coeffs), world.environment->PeakProjection(settings.coeffs), {}};
  for (int i = 0; i < settings.coeffs; ++i)
    for (int c = 0; c < 3; ++c) view.rest.c[i][c] -= view.peaks.c[i][c];
  {
    // Every ray count a probe may be baked with: the setting, doubled up to the cap of a target.
    const int most = settings.noiseTarget > 0.0 ? (settings.maxRays > 0 ? settings.maxRays : 16 * settings.rays) : settings.rays;
    for (int n = settings.rays; n == settings.rays || n <= most; n *= 2) {
      view.means.emplace_back(n, view.sky->MeanOutsidePeaks(4 * n));
    }
  }
  const SurfaceCache cache(world, sets, settings.rays, settings.cacheRays, settings.seed, shard);
  std::vector<ProbeTask> tasks;  // the shard's probes; probe t of the bake is its id
  ProbeBakeResult result;
  size_t t = 0;
  for (size_t s = 0; s < sets.size(); ++s) {
    result.sets.emplace_back(sets[s].Count());
    for (size_t k = 0; k < sets[s].Count(); ++k, ++t)
      if (shard.Holds(t)) tasks.push_back({s, k, t});
  }
  tbb::parallel_for(size_t(0), tasks.size(), [&](size_t i) {
    const ProbeTask& task = tasks[i];
    uint64_t cast = 0;
    BakedProbe probe = BakeOne(world, view, cache, sets[task.set], task.index, task.id, settings, cast);
    if (settings.noiseTarget > 0.0) {
      const int most = settings.maxRays > 0 ? settings.maxRays : 16 * settings.rays;
      ProbeBakeSettings more = settings;
      // The last three bakes' own estimates, as variances times their rays (constant as 1/√N).
      double recent[3] = {probe.noise * probe.noise * more.rays, 0.0, 0.0};
      int bakes = 1;
      while (probe.noise > settings.noiseTarget && more.rays * 2 <= most) {
        more.rays *= 2;
        probe = BakeOne(world, view, cache, sets[task.set], task.index, task.id, more, cast);
        // Pooled with the two bakes before, each scaled to these rays as 1/√N: each has only the
        // four groups' three degrees of freedom, and a probe stops on the first that comes out
        // under the target, so one estimate alone stops it when it is low by chance. With one
        // estimate, or two pooled, the noise of the probes that stopped was 0.64–0.69× their
        // true error (over the example room's grid at --rays 256 --noise-target 0.03, in the room
        // lit through an opening at 0.05); with three 0.75× and 0.84×; with every bake's, 1.6×
        // where the error falls faster than 1/√N (ProbeBake.NoiseEstimateTracksTheTrueError).
        recent[bakes % 3] = probe.noise * probe.noise * more.rays;
        ++bakes;
        const int pooled = std::min(bakes, 3);
        probe.noise = std::sqrt((recent[0] + recent[1] + recent[2]) / (pooled * double(more.rays)));
      }
    }
    probe.cast = cast;
    result.sets[task.set][task.index] = probe;
    if (onProbeDone) onProbeDone(cast);
  });
  result.rays = result.cacheRays = cache.RaysCast();
  result.cacheCells = cache.Cells();
  for (const auto& set : result.sets)
    for (const BakedProbe& p : set) result.rays += p.cast;
  return result;
}

void FinishProbeBake(const std::vector<ProbeSet>& sets, const ProbeBakeSettings& settings, ProbeBakeResult& result) {
  for (size_t s = 0; s < sets.size(); ++s) FillInvalid(sets[s], result.sets[s]);
  result.rays = result.cacheRays;
  result.missedNoiseTarget = 0;
  result.worstNoise = 0;
  for (const auto& set : result.sets)
    for (const BakedProbe& p : set) {
      result.rays += p.cast;
      if (settings.noiseTarget <= 0.0 || !p.valid) continue;  // inside geometry: its rays measure nothing a consumer sees
      result.missedNoiseTarget += p.noise > settings.noiseTarget;
      result.worstNoise = std::max(result.worstNoise, p.noise);
    }
}

ProbeBakeResult BakeProbes(const BakeWorld& world, const std::vector<ProbeSet>& sets, const ProbeBakeSettings& settings,
                           const std::function<void(uint64_t)>& onProbeDone) {
  ProbeBakeResult result = BakeProbeShard(world, sets, settings, Shard{}, onProbeDone);
  FinishProbeBake(sets, settings, result);
  return result;
}

}  // namespace probebake
