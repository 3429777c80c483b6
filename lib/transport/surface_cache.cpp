#include "probebake/transport/surface_cache.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "probebake/transport/probe_bake.h"
#include "probebake/trace/ray_tracer_detail.h"

namespace probebake {
namespace {

double Luminance(const Vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// Where a probe ray lands: its cell and the point, for picking each cell's gather point.
struct Landing {
  SurfaceCache::Key key;
  double offCentre;  // squared distance to the cell's centre, in cells
  uint64_t probe;
  uint32_t ray;
  bool held;  // the probe is the shard's
  Vec3 position, normal;
};

// G directions on the hemisphere about n with density cos θ / π, stratified: a Fibonacci
// spiral of the disc (equal areas) lifted onto the hemisphere, turned by a random angle.
std::vector<Vec3> StratifiedCosineDirections(const Vec3& n, int count, Rng& rng) {
  const double sign = std::copysign(1.0, n.z), a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const Vec3 t{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Vec3 bt{b, sign + n.y * n.y * a, -n.y};
  const double golden = kPi * (3.0 - std::sqrt(5.0)), turn = kTwoPi * rng.Uniform(), shift = rng.Uniform();
  std::vector<Vec3> out(static_cast<size_t>(count));
  for (int g = 0; g < count; ++g) {
    const double r2 = (g + shift) / count, r = std::sqrt(r2), phi = turn + golden * g;
    out[size_t(g)] = r * std::cos(phi) * t + r * std::sin(phi) * bt + std::sqrt(std::max(0.0, 1.0 - r2)) * n;
  }
  return out;
}

}  // namespace

SurfaceCache::Key SurfaceCache::KeyOf(const Vec3& p, const Vec3& n, double distance) {
  Key k{};
  k.level = int32_t(std::floor(std::log2(std::max(distance * kCellAngle, 1e-9))));
  const double size = std::ldexp(1.0, k.level);
  k.x = int64_t(std::floor(p.x / size));
  k.y = int64_t(std::floor(p.y / size));
  k.z = int64_t(std::floor(p.z / size));
  const Vec3 m = glm::abs(n);
  const int axis = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  k.face = 2 * axis + (n[axis] < 0.0);
  return k;
}

SurfaceCache::SurfaceCache(const BakeWorld& world, const std::vector<ProbeSet>& sets, int probeRays, int gatherRays, uint64_t seed,
                           const Shard& shard) {
  if (world.bounces < 1 || gatherRays <= 0 || probeRays <= 0) return;
  const RayTracer& tracer = *world.tracer;
  // Where every probe's rays land (as BakeOne draws its directions).
  std::vector<std::pair<size_t, size_t>> probes;
  for (size_t s = 0; s < sets.size(); ++s)
    for (size_t k = 0; k < sets[s].Count(); ++k) probes.emplace_back(s, k);
  std::vector<std::vector<Landing>> landed(probes.size());
  tbb::parallel_for(size_t(0), probes.size(), [&](size_t t) {
    const Vec3 at = sets[probes[t].first].Position(probes[t].second);
    Rng dirRng(StreamSeed(seed, t, 0x5eedull));
    const ProbeDirectionSet dirs = ProbeDirections(probeRays, dirRng);
    RayBatch batch;
    for (const Vec3& d : dirs.directions) batch.Add(at, d, INFINITY);
    tracer.Intersect(batch);
    for (size_t k = 0; k < dirs.directions.size(); ++k) {
      const RayHit hit = tracer.Hit(batch, k);
      if (!hit.hit) continue;
      const SurfacePoint s = Shade(tracer, hit, at, dirs.directions[k]);
      if (s.absorbs) continue;
      const Key key = KeyOf(s.position, s.normal, hit.t);
      const double size = std::ldexp(1.0, key.level);
      const Vec3 centre = (Vec3(double(key.x), double(key.y), double(key.z)) + 0.5) * size;
      const Vec3 off = (s.position - centre) / size;
      landed[t].push_back({key, glm::dot(off, off), uint64_t(t), uint32_t(k), shard.Holds(t), s.position, s.normal});
    }
  });
  std::vector<Landing> all;
  for (auto& l : landed) {
    cast_ += uint64_t(probeRays);
    all.insert(all.end(), l.begin(), l.end());
  }
  std::sort(all.begin(), all.end(), [](const Landing& a, const Landing& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.offCentre != b.offCentre) return a.offCentre < b.offCentre;
    return std::pair(a.probe, a.ray) < std::pair(b.probe, b.ray);
  });
  // One cell per key, gathered at its landing nearest the centre, if a probe of the shard lands there.
  std::vector<const Landing*> gatherAt;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    bool held = false;
    while (j < all.size() && all[j].key == all[i].key) held |= all[j++].held;
    if (held) gatherAt.push_back(&all[i]);
    i = j;
  }
  cells_.resize(gatherAt.size());
  BakeWorld gatherWorld = world;
  gatherWorld.bounces = world.bounces - 1;
  gatherWorld.fromSurfaceCache = true;
  std::vector<uint64_t> cellCast(gatherAt.size(), 0);
  tbb::parallel_for(size_t(0), gatherAt.size(), [&](size_t c) {
    const Landing& l = *gatherAt[c];
    BakeWorld cellWorld = gatherWorld;
    cellWorld.surfaceNormal = l.normal;
    const Key& key = l.key;
    const uint64_t id = MixBits(MixBits(MixBits(uint64_t(key.level) * 8 + uint64_t(key.face)) ^ uint64_t(key.x)) ^ uint64_t(key.y)) ^ uint64_t(key.z);
    const StreamSeeds streams(seed ^ 0xcac4e5eedull, id);
    Rng dirRng(streams(0));
    const std::vector<Vec3> dirs = StratifiedCosineDirections(l.normal, gatherRays, dirRng);
    std::vector<Rng> rngs;
    rngs.reserve(dirs.size());
    for (size_t g = 0; g < dirs.size(); ++g) rngs.emplace_back(streams(g + 1));
    std::vector<ProbeRayResult> results(dirs.size());
    const Vec3 origin = l.position + world.epsilon * l.normal;
    probebake::TraceProbeRays(cellWorld, origin, dirs, rngs, results);
    // The emitters' direct light at the cell: a draw per gather ray, combined with the gather
    // rays' hits of the same emitters by the power heuristic (as the integrator's vertices do).
    std::vector<Vec3> emitted(dirs.size(), Vec3(0, 0, 0));
    if (world.emitters && !world.emitters->Empty()) {
      RayBatch shadows;
      std::vector<uint32_t> of;
      for (size_t g = 0; g < dirs.size(); ++g) {
        const LightSample e = world.emitters->Sample({l.position, l.normal, world.epsilon}, rngs[g]);
        const double cs = glm::dot(l.normal, e.towardLight);
        if (!(cs > 0.0 && e.lit)) continue;
        // E's estimate is π × the mean of L; this draw adds cs·Le·cosL/(pdf d²) × its weight to E.
        emitted[g] = e.arrival * (PowerHeuristicOverPdf(cs, e) / kPi);
        shadows.Add(origin, e.towardLight, e.shadowDistance);
        of.push_back(uint32_t(g));
      }
      tracer.Occluded(shadows);
      for (size_t q = 0; q < of.size(); ++q) {
        ++results[of[q]].rays;
        if (shadows.Blocked(q)) emitted[of[q]] = Vec3(0, 0, 0);
      }
    }
    // E = ∫ L cos dω ≈ π × the mean of L over cosine-distributed directions.
    Vec3 sum(0, 0, 0);
    double lum = 0, lum2 = 0;
    for (size_t g = 0; g < results.size(); ++g) {
      const ProbeRayResult& r = results[g];
      sum += r.radiance + emitted[g];
      const double y = kPi * Luminance(r.radiance + emitted[g]);
      lum += y;
      lum2 += y * y;
      cellCast[c] += r.rays;
    }
    const double g = double(gatherRays);
    cells_[c].key = key;
    cells_[c].irradiance = (kPi / g) * sum;
    cells_[c].variance = gatherRays > 1 ? std::max(0.0, (lum2 - lum * lum / g) / (g - 1)) / g : 0.0;
  });
  for (uint64_t n : cellCast) cast_ += n;
}

int32_t SurfaceCache::Find(const Key& key) const {
  const auto it = std::lower_bound(cells_.begin(), cells_.end(), key, [](const Cell& c, const Key& k) { return c.key < k; });
  return it != cells_.end() && it->key == key ? int32_t(it - cells_.begin()) : -1;
}

void SurfaceCache::TraceProbeRays(const BakeWorld& world, const Vec3& origin, std::span<const Vec3> directions, std::span<Rng> rngs,
                                  std::span<ProbeRayResult> results, std::vector<int32_t>& cellOf, std::vector<double>& cellWeight) const {
  const RayTracer& tracer = *world.tracer;
  const Environment& env = *world.environment;
  const size_t n = directions.size();
  cellOf.assign(n, -1);
  cellWeight.assign(n, 0.0);
  RayBatch batch;
  for (const Vec3& d : directions) batch.Add(origin, d, INFINITY);
  tracer.Intersect(batch);
  // The first hits' direct light, as shadow rays queued with what each adds if clear.
  struct Pending {
    uint32_t ray;
    Vec3 radiance;
  };
  std::vector<Pending> pending;
  RayBatch shadows;
  std::vector<uint32_t> uncached;
  for (size_t k = 0; k < n; ++k) {
    ProbeRayResult& r = results[k];
    r = ProbeRayResult{};
    r.rays = 1;
    const Vec3& d = directions[k];
    const RayHit hit = tracer.Hit(batch, k);
    if (!hit.hit) {
      r.escaped = true;
      r.radiance = env.Radiance(d);
      continue;
    }
    const SurfacePoint s = Shade(tracer, hit, origin, d);
    r.backFace = s.backFace;
    if (s.absorbs) continue;
    const int32_t cell = Find(KeyOf(s.position, s.normal, hit.t));
    if (cell < 0) {
      uncached.push_back(uint32_t(k));
      continue;
    }
    const Vec3 reflect = s.albedo * kInvPi;
    r.radiance = s.emission + reflect * cells_[size_t(cell)].irradiance;
    r.firstEmission = s.emission;
    cellOf[k] = cell;
    cellWeight[k] = Luminance(reflect);
    const Vec3 offset = s.position + world.epsilon * s.normal;
    Rng& rng = rngs[k];
    for (const LightSource* light : world.lightSet->All()) {
      if (light->Kind() == LightKind::Surface) continue;  // the emitters: in the cell's irradiance
      const LightSample a = light->Sample({s.position, s.normal, world.epsilon}, rng);
      const double c = glm::dot(s.normal, a.towardLight);
      if (!(c > 0.0) || !a.lit) continue;
      shadows.Add(offset, a.towardLight, a.shadowDistance);
      pending.push_back({uint32_t(k), reflect * a.arrival * NextEventScale(light->Kind(), c, a)});
    }
    // The peaks: kPeakDraws draws stratified over them (a studio's lamps, a sun partly hidden).
    for (int j = 0; j < kPeakDraws && env.HasPeaks(); ++j) {
      const auto e = env.DrawPeak((j + rng.Uniform()) / kPeakDraws, rng);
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
  for (size_t i = 0; i < uncached.size(); ++i) {
    traced[i].rays += results[uncached[i]].rays;
    results[uncached[i]] = traced[i];
  }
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
