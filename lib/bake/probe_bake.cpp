#include "bake/probe_bake.h"

#include <glm/mat3x3.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <optional>
#include <limits>

#include "sh/projection.h"
#include "sphere/octahedral.h"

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
};

BakedProbe BakeOne(const BakeWorld& world, const ProbeSet& set, size_t index, uint64_t probeId, const ProbeBakeSettings& settings,
                   uint64_t& cast) {
  BakedProbe probe;
  probe.requested = probe.position = set.Position(index);
  const int n = settings.rays;
  const double weight = kFourPi / n;
  auto gather = [&](const Vec3& at, ShCoeffs& sh, double groupL0[4], int& backFaces) {
    ShAccumulator acc(settings.coeffs);
    Rng dirRng(StreamSeed(settings.seed, probeId, 0x5eedull));
    const ProbeDirectionSet set = ProbeDirections(n, dirRng);
    const std::vector<Vec3>& dirs = set.directions;
    std::vector<Rng> rngs;
    rngs.reserve(n);
    const StreamSeeds pathSeeds(settings.seed, probeId);
    for (int k = 0; k < n; ++k) rngs.emplace_back(pathSeeds(uint64_t(k) + 1));
    std::vector<ProbeRayResult> results(n);
    TraceProbeRays(world, at, dirs, rngs, results);
    backFaces = 0;
    for (int k = 0; k < n; ++k) {
      const ProbeRayResult& r = results[k];
      cast += r.rays;
      backFaces += r.backFace;
      acc.Add(dirs[k], {r.radiance.x, r.radiance.y, r.radiance.z}, weight);
      // Groups of every fourth point along the spiral: each a good set on its own, so their
      // spread measures the bounces' noise, not how finely one group covers the sphere (every
      // fourth point along the curve covers it coarser than the whole set does, and the estimate
      // came out at 1.75× the true error at 4096 rays, against 1.3× for these).
      groupL0[set.spiralIndex[k] % 4] += 0.2126 * r.radiance.x + 0.7152 * r.radiance.y + 0.0722 * r.radiance.z;
    }
    sh = acc.Sum();
  };
  ShCoeffs sh;
  double groups[4] = {0, 0, 0, 0};
  int backFaces = 0;
  gather(probe.position, sh, groups, backFaces);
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
          gather(probe.position, sh, groups, backFaces);
          probe.backFaceFraction = double(backFaces) / n;
          probe.valid = probe.backFaceFraction <= settings.backFaceThreshold;
          break;
        }
      }
    }
  }
  // Punctual lights the probe sees, as deltas: L_i += E · Y_i(ω_light).
  ShAccumulator deltas(settings.coeffs);
  for (const BakeLight& light : world.lights) {
    if (light.settings.contribution != LightContribution::All) continue;
    const LightArrival a = ArriveFrom(light, probe.position);
    if (a.illuminance.x <= 0 && a.illuminance.y <= 0 && a.illuminance.z <= 0) continue;
    ++cast;
    if (world.tracer->Occluded(probe.position, a.towardLight, 0.0, std::isinf(a.distance) ? INFINITY : a.distance * (1.0 - 1e-6))) continue;
    deltas.Add(a.towardLight, {a.illuminance.x, a.illuminance.y, a.illuminance.z}, 1.0);
  }
  for (int i = 0; i < settings.coeffs; ++i)
    for (int c = 0; c < 3; ++c) sh.c[i][c] += deltas.Sum().c[i][c];
  // The spread of the four groups' means: the standard error of the mean radiance.
  double mean = 0, var = 0;
  for (double g : groups) mean += g / (n / 4.0) / 4.0;
  for (double g : groups) var += (g / (n / 4.0) - mean) * (g / (n / 4.0) - mean) / 3.0;
  probe.noise = mean > 0 ? std::sqrt(var / 4.0) / mean : 0.0;
  probe.sh = settings.window == ShWindow::None ? sh : ApplyShWindow(sh, settings.window).sh;
  probe.rays = n;
  return probe;
}

void FillInvalid(const ProbeSet& set, std::vector<BakedProbe>& probes) {
  // Grids: the mean of valid (or already filled) neighbours, sweeping until nothing changes.
  // Point lists, and grid probes with no such neighbour: the nearest valid probe.
  bool changed = true;
  while (changed && set.kind == ProbeSet::Kind::Grid) {
    changed = false;
    for (size_t k = 0; k < probes.size(); ++k) {
      if (probes[k].valid || probes[k].filled) continue;
      ShCoeffs sum;
      sum.count = probes[k].sh.count;
      int used = 0;
      for (size_t nb : set.Neighbours(k)) {
        if (!probes[nb].valid && !probes[nb].filled) continue;
        for (int i = 0; i < sum.count; ++i)
          for (int c = 0; c < 3; ++c) sum.c[i][c] += probes[nb].sh.c[i][c];
        ++used;
      }
      if (used == 0) continue;
      for (int i = 0; i < sum.count; ++i)
        for (double& v : sum.c[i]) v /= used;
      probes[k].sh = sum;
      probes[k].filled = changed = true;
    }
  }
  for (BakedProbe& p : probes) {
    if (p.valid || p.filled) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const BakedProbe& q : probes)
      if (q.valid && glm::length(q.position - p.position) < best) {
        best = glm::length(q.position - p.position);
        p.sh = q.sh;
        p.filled = true;
      }
  }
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

ProbeBakeResult BakeProbes(const BakeWorld& given, const std::vector<ProbeSet>& sets, const ProbeBakeSettings& settings,
                           const std::function<void(uint64_t)>& onProbeDone) {
  BakeWorld world = given;
  for (BakeLight& l : world.lights) l.Prepare();
  std::optional<EmitterSampler> emitters;
  if (!world.emitters) world.emitters = &emitters.emplace(world.tracer->GetScene());
  std::vector<ProbeTask> tasks;
  ProbeBakeResult result;
  for (size_t s = 0; s < sets.size(); ++s) {
    result.sets.emplace_back(sets[s].Count());
    for (size_t k = 0; k < sets[s].Count(); ++k) tasks.push_back({s, k});
  }
  std::atomic<uint64_t> rays{0};
  tbb::parallel_for(size_t(0), tasks.size(), [&](size_t t) {
    uint64_t cast = 0;
    BakedProbe probe = BakeOne(world, sets[tasks[t].set], tasks[t].index, t, settings, cast);
    if (settings.noiseTarget > 0.0) {
      const int most = settings.maxRays > 0 ? settings.maxRays : 16 * settings.rays;
      ProbeBakeSettings more = settings;
      while (probe.noise > settings.noiseTarget && more.rays * 2 <= most) {
        more.rays *= 2;
        probe = BakeOne(world, sets[tasks[t].set], tasks[t].index, t, more, cast);
      }
    }
    result.sets[tasks[t].set][tasks[t].index] = probe;
    rays += cast;
    if (onProbeDone) onProbeDone(cast);
  });
  for (size_t s = 0; s < sets.size(); ++s) FillInvalid(sets[s], result.sets[s]);
  result.rays = rays;
  return result;
}

}  // namespace probebake
