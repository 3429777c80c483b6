#include "transport/surface_cache.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>

#include "transport/probe_bake.h"

namespace probebake {
namespace {

double Luminance(const Vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// Where a probe ray lands: a gather point for its cell.
struct Landing {
  Vec3 position, normal;
  int32_t level;  // its finest cell's
};
constexpr int32_t kNoLanding = std::numeric_limits<int32_t>::min();  // the ray left, or hit a back face that absorbs

// Direction g of `count` on the hemisphere about n with density cos θ / π, stratified: a
// Fibonacci spiral of the disc (equal areas) lifted onto the hemisphere, turned by `turn` and
// shifted by `shift` along the spiral (the cell's two random numbers).
Vec3 StratifiedCosineDirection(const Vec3& n, int g, int count, double turn, double shift) {
  const double sign = std::copysign(1.0, n.z), a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const Vec3 t{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Vec3 bt{b, sign + n.y * n.y * a, -n.y};
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const double r2 = (g + shift) / count, r = std::sqrt(r2), phi = turn + golden * g;
  return r * std::cos(phi) * t + r * std::sin(phi) * bt + std::sqrt(std::max(0.0, 1.0 - r2)) * n;
}

}  // namespace

uint64_t SurfaceCache::Hash(const Key& key) {
  return MixBits(MixBits(MixBits(MixBits(uint64_t(key.level) * 8 + uint64_t(key.face)) ^ uint64_t(key.x)) ^ uint64_t(key.y)) ^ uint64_t(key.z));
}

int32_t SurfaceCache::LevelOf(double distance) { return int32_t(std::floor(std::log2(std::max(distance * kCellAngle, 1e-9)))); }

SurfaceCache::Key SurfaceCache::KeyOf(const Vec3& p, const Vec3& n, int32_t level) {
  Key k{};
  k.level = level;
  const double size = std::ldexp(1.0, level);
  k.x = int64_t(std::floor(p.x / size));
  k.y = int64_t(std::floor(p.y / size));
  k.z = int64_t(std::floor(p.z / size));
  const Vec3 m = glm::abs(n);
  const int axis = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  k.face = 2 * axis + (n[axis] < 0.0);
  return k;
}

SurfaceCache::SurfaceCache(const BakeWorld& world, const std::vector<ProbeSet>& sets, int probeRays, int gatherRays, uint64_t seed, const Shard& shard)
    : probeRays_(probeRays) {
  if (world.bounces < 1 || gatherRays <= 0 || probeRays <= 0) return;
  const RayTracer& tracer = *world.tracer;
  // Where every probe's rays land (as BakeOne draws its directions); the shard's probes keep
  // their hits for ShadeProbeRays.
  std::vector<Vec3> positions;
  for (const ProbeSet& set : sets)
    for (size_t k = 0; k < set.Count(); ++k) positions.push_back(set.Position(k));
  // Landing i = t × probeRays + k is ray k of probe t: the bake's order, with no copy.
  const size_t rays = size_t(probeRays);
  std::vector<Landing> all(positions.size() * rays);
  for (uint64_t t = 0; t < positions.size(); ++t)
    if (shard.Holds(t)) probes_.push_back({t, {}, {}});
  tbb::parallel_for(size_t(0), positions.size(), [&](size_t t) {
    const Vec3 at = positions[t];
    Rng dirRng(StreamSeed(seed, t, 0x5eedull));
    const ProbeDirectionSet dirs = ProbeDirections(probeRays, dirRng);
    RayBatch batch;
    for (const Vec3& d : dirs.directions) batch.Add(at, d, INFINITY);
    tracer.Intersect(batch);
    const auto held = std::lower_bound(probes_.begin(), probes_.end(), uint64_t(t), [](const ProbeHits& p, uint64_t id) { return p.probe < id; });
    const bool holds = held != probes_.end() && held->probe == t;
    if (holds) held->hits.resize(rays);
    for (size_t k = 0; k < rays; ++k) {
      const RayHit hit = tracer.Hit(batch, k);
      if (holds) held->hits[k] = hit;
      Landing& l = all[t * rays + k];
      l.level = kNoLanding;
      if (!hit.hit) continue;
      const SurfacePoint s = Shade(tracer, hit, at, dirs.directions[k]);
      if (s.absorbs) continue;
      l = {s.position, s.normal, LevelOf(hit.t)};
    }
  });
  cast_ = uint64_t(probeRays) * positions.size();
  auto probeOf = [&](size_t i) { return uint64_t(i / rays); };
  // Cells level by level from the finest: a key that at least `enough` landings share becomes a
  // cell of them; the others move a level up, at most kCoarserLevels above their own.
  const double perLanding = double(gatherRays) / kLandingsPerGatherUnit;
  const size_t enough = size_t(std::ceil(kMinGathers / perLanding));
  struct Made {
    uint64_t id;                     // its key's hash: its streams' seed
    std::vector<uint32_t> landings;  // in the bake's order
  };
  std::vector<Made> made;
  {
    std::vector<uint32_t> order;
    for (size_t i = 0; i < all.size(); ++i)
      if (all[i].level != kNoLanding) order.push_back(uint32_t(i));
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return all[a].level < all[b].level; });
    std::vector<uint32_t> active, left;
    // Grouped by the key's 64-bit hash, not the key (a sort of 16-byte pairs): two keys of one
    // hash would only share a cell, the same in every run.
    std::vector<std::pair<uint64_t, uint32_t>> keyed;
    size_t next = 0;
    int32_t level = order.empty() ? 0 : all[order[0]].level;
    while (next < order.size() || !active.empty()) {
      if (active.empty()) level = std::max(level, all[order[next]].level);
      while (next < order.size() && all[order[next]].level == level) active.push_back(order[next++]);
      keyed.resize(active.size());
      tbb::parallel_for(size_t(0), active.size(), [&](size_t a) {
        keyed[a] = {Hash(KeyOf(all[active[a]].position, all[active[a]].normal, level)), active[a]};
      });
      tbb::parallel_sort(keyed.begin(), keyed.end());
      left.clear();
      for (size_t a = 0; a < keyed.size();) {
        size_t b = a;
        while (b < keyed.size() && keyed[b].first == keyed[a].first) ++b;
        if (b - a >= enough) {
          Made& cell = made.emplace_back();
          cell.id = keyed[a].first;
          for (size_t i = a; i < b; ++i) cell.landings.push_back(keyed[i].second);
        } else {
          for (size_t i = a; i < b; ++i)
            if (all[keyed[i].second].level + kCoarserLevels > level) left.push_back(keyed[i].second);
        }
        a = b;
      }
      active.swap(left);
      ++level;
    }
  }
  // The cells the shard's probes use, gathered; each held probe's rays told their cell.
  for (ProbeHits& p : probes_) p.cellOf.assign(rays, -1);
  std::vector<const Made*> gathered;
  for (const Made& m : made) {
    const bool used = std::any_of(m.landings.begin(), m.landings.end(), [&](uint32_t i) { return shard.Holds(probeOf(i)); });
    if (!used) continue;
    for (uint32_t i : m.landings) {
      const auto held = std::lower_bound(probes_.begin(), probes_.end(), probeOf(i), [](const ProbeHits& p, uint64_t id) { return p.probe < id; });
      if (held != probes_.end() && held->probe == probeOf(i)) held->cellOf[i % rays] = int32_t(gathered.size());
    }
    gathered.push_back(&m);
  }
  cells_.resize(gathered.size());
  BakeWorld gatherWorld = world;
  gatherWorld.bounces = world.bounces - 1;
  std::vector<uint64_t> cellCast(gathered.size(), 0);
  const Scene& scene = tracer.GetScene();
  // Gathered a few cells to a call, so that their paths go to Embree in full waves.
  constexpr size_t kCellsPerCall = 8;
  // Each cell's gathers in proportion to the probe rays that land in it (the allocation that
  // minimises the probes' summed variance for the rays spent), at least kMinGathers.
  std::vector<int> gathers(gathered.size());
  for (size_t c = 0; c < gathered.size(); ++c)
    gathers[c] = std::max(kMinGathers, int(std::lround(perLanding * double(gathered[c]->landings.size()))));
  tbb::parallel_for(size_t(0), (gathered.size() + kCellsPerCall - 1) / kCellsPerCall, [&](size_t chunk) {
    const size_t first = chunk * kCellsPerCall, last = std::min(gathered.size(), first + kCellsPerCall);
    std::vector<Vec3> origins, normals, dirs, at;
    std::vector<Rng> rngs;
    std::vector<size_t> start;
    for (size_t c = first; c < last; ++c) {
      const Made& cell = *gathered[c];
      const int gatherRays = gathers[c];
      start.push_back(dirs.size());
      const StreamSeeds streams(seed ^ 0xcac4e5eedull, cell.id);
      Rng dirRng(streams(0));
      const double turn = kTwoPi * dirRng.Uniform(), shift = dirRng.Uniform();
      for (int g = 0; g < gatherRays; ++g) {
        // Gather points spread evenly over the cell's landings (in the bake's order: over its
        // probes in proportion to the rays each lands there).
        const Landing& l = all[cell.landings[size_t((g + 0.5) * double(cell.landings.size()) / gatherRays)]];
        at.push_back(l.position);
        normals.push_back(l.normal);
        origins.push_back(l.position + world.epsilon * l.normal);
        dirs.push_back(StratifiedCosineDirection(l.normal, g, gatherRays, turn, shift));
        rngs.emplace_back(streams(uint64_t(g) + 1));
      }
    }
    std::vector<ProbeRayResult> results(dirs.size());
    TraceSurfacePaths(gatherWorld, origins, normals, dirs, rngs, results);
    // The emitters' direct light at each gather point: a draw per gather path, combined with the
    // path's first hit of the same emitters by the power heuristic (as the integrator's vertices do).
    std::vector<Vec3> emitted(dirs.size(), Vec3(0, 0, 0));
    if (world.emitters && !world.emitters->Empty()) {
      RayBatch shadows;
      std::vector<uint32_t> of;
      for (size_t g = 0; g < dirs.size(); ++g) {
        const EmitterSampler::Sample e = world.emitters->Draw(rngs[g]);
        Vec3 toLight = e.position - at[g];
        const double dist2 = glm::dot(toLight, toLight), dist = std::sqrt(dist2);
        toLight *= 1.0 / dist;
        const double cs = glm::dot(normals[g], toLight), cosSigned = -glm::dot(e.normal, toLight);
        const double cosLight = e.material->doubleSided ? std::abs(cosSigned) : cosSigned;
        if (!(cs > 0.0 && cosLight > 0.0 && dist > world.epsilon)) continue;
        const double light = e.pdfArea * dist2, bsdf = cosLight * cs * kInvPi;
        // E's estimate is π × the mean of L; this draw adds cs·Le·cosL/(pdf d²) × its weight to E.
        emitted[g] = scene.Emission(e.triangle, e.u, e.v) * (cs * light * cosLight / (light * light + bsdf * bsdf) / kPi);
        shadows.Add(origins[g], toLight, dist * (1.0 - 1e-4));
        of.push_back(uint32_t(g));
      }
      tracer.Occluded(shadows);
      for (size_t q = 0; q < of.size(); ++q) {
        ++results[of[q]].rays;
        if (shadows.Blocked(q)) emitted[of[q]] = Vec3(0, 0, 0);
      }
    }
    // E = ∫ L cos dω ≈ π × the mean of L over cosine-distributed directions.
    for (size_t c = first; c < last; ++c) {
      const int gatherRays = gathers[c];
      Vec3 sum(0, 0, 0);
      double lum = 0, lum2 = 0;
      for (size_t g = start[c - first], end = g + size_t(gatherRays); g < end; ++g) {
        const ProbeRayResult& r = results[g];
        sum += r.radiance + emitted[g];
        const double y = kPi * Luminance(r.radiance + emitted[g]);
        lum += y;
        lum2 += y * y;
        cellCast[c] += r.rays;
      }
      const double g = double(gatherRays);
      cells_[c].irradiance = (kPi / g) * sum;
      cells_[c].variance = gatherRays > 1 ? std::max(0.0, (lum2 - lum * lum / g) / (g - 1)) / g : 0.0;
    }
  });
  for (uint64_t n : cellCast) cast_ += n;
  if (cells_.empty()) probes_.clear();
}

bool SurfaceCache::Holds(uint64_t probe, int rays) const {
  if (rays != probeRays_) return false;
  const auto it = std::lower_bound(probes_.begin(), probes_.end(), probe, [](const ProbeHits& p, uint64_t id) { return p.probe < id; });
  return it != probes_.end() && it->probe == probe;
}

void SurfaceCache::ShadeProbeRays(const BakeWorld& world, uint64_t probe, const Vec3& origin, std::span<const Vec3> directions,
                                  std::span<Rng> rngs, Rng& peakRng, std::span<ProbeRayResult> results, std::vector<int32_t>& cellOf,
                                  std::vector<double>& cellWeight) const {
  const RayTracer& tracer = *world.tracer;
  const Scene& scene = tracer.GetScene();
  const Environment& env = *world.environment;
  const ProbeHits& held = *std::lower_bound(probes_.begin(), probes_.end(), probe, [](const ProbeHits& p, uint64_t id) { return p.probe < id; });
  const size_t n = directions.size();
  cellOf.assign(n, -1);
  cellWeight.assign(n, 0.0);
  // The first hits' direct light, as shadow rays queued with what each adds if clear.
  struct Pending {
    uint32_t ray;
    Vec3 radiance;
  };
  std::vector<Pending> pending;
  RayBatch shadows;
  std::vector<uint32_t> uncached;
  // The peak draws of all cached hits follow one golden-ratio sequence from a random start:
  // any run of consecutive hits (a patch of floor, a lamp's shadow) gets draws spread over the
  // peaks, as several draws per hit would, at one shadow ray per hit.
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double u = peakRng.Uniform();
  for (size_t k = 0; k < n; ++k) {
    ProbeRayResult& r = results[k];
    r = ProbeRayResult{};  // its first ray was cast with the cache's
    const Vec3& d = directions[k];
    const RayHit& hit = held.hits[k];
    if (!hit.hit) {
      r.escaped = true;
      r.radiance = env.Radiance(d);
      continue;
    }
    const SurfacePoint s = Shade(tracer, hit, origin, d);
    r.backFace = s.backFace;
    if (s.backFace) r.backFaceSource = scene.SourceOf(hit.instance, hit.triangle);
    if (s.absorbs) continue;
    const int32_t cell = held.cellOf[k];
    if (cell < 0) {
      uncached.push_back(uint32_t(k));
      continue;
    }
    const Vec3 reflect = s.albedo * kInvPi;
    r.radiance = s.emission + reflect * cells_[size_t(cell)].irradiance;
    cellOf[k] = cell;
    cellWeight[k] = Luminance(reflect);
    const Vec3 offset = s.position + world.epsilon * s.normal;
    for (const BakeLight& light : world.lights) {
      const LightArrival a = ArriveFrom(light, s.position);
      const double c = glm::dot(s.normal, a.towardLight);
      if (!(c > 0.0) || !(a.illuminance.x > 0 || a.illuminance.y > 0 || a.illuminance.z > 0)) continue;
      shadows.Add(offset, a.towardLight, std::isinf(a.distance) ? INFINITY : a.distance * (1.0 - 1e-6));
      pending.push_back({uint32_t(k), reflect * a.illuminance * c});
    }
    for (int j = 0; j < kPeakDraws && env.HasPeaks(); ++j) {
      u += golden;
      u -= std::floor(u);
      const auto e = env.DrawPeak(u, rngs[k]);
      const double c = e ? glm::dot(s.normal, e->direction) : 0.0;
      if (c > 0.0 && e->pdf > 0.0) {
        shadows.Add(offset, e->direction, INFINITY);
        pending.push_back({uint32_t(k), reflect * e->radiance * (c / (e->pdf * kPeakDraws))});
      }
    }
  }
  tracer.Occluded(shadows);
  for (size_t q = 0; q < pending.size(); ++q) {
    ++results[pending[q].ray].rays;
    if (!shadows.Blocked(q)) results[pending[q].ray].radiance += pending[q].radiance;
  }
  if (uncached.empty()) return;
  // Hits outside the cache: traced as paths from the probe, as without it.
  std::vector<Vec3> dirs;
  std::vector<Rng> streams;
  for (uint32_t k : uncached) {
    dirs.push_back(directions[k]);
    streams.push_back(rngs[k]);
  }
  std::vector<ProbeRayResult> traced(uncached.size());
  probebake::TraceProbeRays(world, origin, dirs, streams, traced);
  for (size_t i = 0; i < uncached.size(); ++i) results[uncached[i]] = traced[i];
}

double SurfaceCache::CacheVariance(const std::vector<int32_t>& cellOf, const std::vector<double>& cellWeight, double rayWeight) const {
  // Σ over cells of (the weight the probe gives the cell)² × the variance of its mean.
  std::vector<std::pair<int32_t, double>> used;
  for (size_t k = 0; k < cellOf.size(); ++k)
    if (cellOf[k] >= 0) used.emplace_back(cellOf[k], rayWeight * cellWeight[k]);
  std::sort(used.begin(), used.end());
  double variance = 0;
  for (size_t i = 0; i < used.size();) {
    double w = 0;
    size_t j = i;
    while (j < used.size() && used[j].first == used[i].first) w += used[j++].second;
    variance += w * w * cells_[size_t(used[i].first)].variance;
    i = j;
  }
  return variance;
}

}  // namespace probebake
