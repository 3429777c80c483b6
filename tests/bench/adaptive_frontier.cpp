// Interpolation error against probe count: uniform grids of growing density against adaptive
// placement (lib/transport/adaptive_placement.h), on the example room (tests/bake/example_room.h:
// a window, a lamp panel and a spot) and on the larger flat of tests/bake/real_scenes.h (lit
// only through an opening and a doorway), under a uniform sky.
// The reference: probes baked at random points of the volume with REFERENCE_RAYS rays; those
// whose rays hit back faces (inside furniture) and those nearer than EXCLUDE to a surface (the
// nearest hit of 128 rays: where a runtime would not sample, an object's centre being further)
// are left out, for every set alike. Probes are baked with RAYS rays (4,096 by default: enough that
// the densest uniform grid's error is interpolation, not noise; the "noise" columns say how much
// of the error the probes' own noise explains). The error at a point is the
// placement's own measure (IrradianceRelativeError: the RMS difference of irradiance over
// 14 normals relative to the reference's mean), of the set's interpolation (SampleAdaptive; a
// uniform grid is sampled as an adaptive set whose every cell is at level 0: plain trilinear,
// invalid probes weighed out). Per bake: probes stored (distinct positions: what a runtime holds
// at least), probes baked in all (with the adaptive tests) and the rays cast, the median, 95th
// percentile and worst error over the points, the same over the points at least CLEARANCE from
// every surface (nearer, any lattice blends probes from both sides of a surface), the 95th
// percentile and worst over the points the densest uniform grid resolves (its own error there
// within RESOLVED; the grids are baked densest first), the median
// irradiance noise of the set's probes (1.63 σ, σ their own estimate of L_0's relative noise, as
// the placement counts it), the bake's seconds and the runtime's bytes (float32 RGB coefficients as
// stored, shared face probes repeated, and the indirection grid at 8 bytes a cell), and the
// distinct probes held but not baked (the transition bricks' interpolated probes).
// CSV on stdout; tests/bench/adaptive_frontier.sh runs it and draws the chart.
//   build/tests/bench/adaptive_frontier [POINTS [REFERENCE_RAYS [RAYS [EXCLUDE [CLEARANCE [SCENES [RESOLVED]]]]]]]
// SCENES: "room,flat" (the default), or one of them; RESOLVED 0.15 by default.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "probebake/transport/adaptive_placement.h"
#include "bake/example_room.h"
#include "bake/probe_accuracy.h"
#include "bake/real_scenes.h"

using namespace probebake;

namespace {

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, size_t(std::lround(q * double(v.size() - 1))))];
}

// A uniform grid as an adaptive set all at level 0 (each cell its 8 corners).
AdaptiveProbeSet UniformAsAdaptive(const ProbeSet& grid, const std::vector<BakedProbe>& probes) {
  AdaptiveProbeSet a;
  a.min = grid.min;
  a.max = grid.max;
  for (int k = 0; k < 3; ++k) a.cells[k] = grid.counts[k] - 1;
  for (int k = 0; k < a.cells[2]; ++k)
    for (int j = 0; j < a.cells[1]; ++j)
      for (int i = 0; i < a.cells[0]; ++i) {
        a.level.push_back(0);
        a.first.push_back(uint32_t(a.probes.size()));
        for (int c = 0; c < 8; ++c)
          a.probes.push_back(
              probes[size_t(i + (c & 1)) + size_t(grid.counts[0]) * (size_t(j + (c >> 1 & 1)) + size_t(grid.counts[1]) * size_t(k + (c >> 2 & 1)))]);
      }
  return a;
}

struct Scenario {
  std::string name;
  Scene scene;
  Vec3 lo, hi;
  std::vector<double> uniform;  // the uniform grids' spacings
};

// The adaptive bakes: coarse spacing, smallest spacing, error target, criteria and their words.
struct AdaptiveRun {
  double coarse, minSpacing, error;
  AdaptiveCriteria criteria;
  std::string words;  // the criteria as ADAPTIVE_RUNS spells them ("" for the defaults)
};

// "surfaces", "centrethirds", "thirds", "centre", "notests", "noinside", "curvature", "nobalance",
// "balanceN" (at most N balance rounds), "transitions", "testraysN" (test probes at N × the rays),
// joined by '+' ("0" or "-": the defaults; "1": surfaces, as before).
AdaptiveCriteria CriteriaFrom(const std::string& words) {
  AdaptiveCriteria c;
  for (size_t at = 0; at < words.size();) {
    const size_t end = std::min(words.find('+', at), words.size());
    const std::string w = words.substr(at, end - at);
    if (w == "surfaces" || w == "1") c.surfaces = true;
    else if (w == "centrethirds") c.tests = AdaptiveTestPoints::CentreAndThirds;
    else if (w == "thirds") c.tests = AdaptiveTestPoints::Thirds;
    else if (w == "centre") c.tests = AdaptiveTestPoints::Centre;
    else if (w == "notests") c.tests = AdaptiveTestPoints::None;
    else if (w == "noinside") c.partlyInside = false;
    else if (w == "curvature") c.curvature = true;
    else if (w == "nobalance") c.balance = false;
    else if (w == "transitions") c.transitions = true;
    else if (w.rfind("balance", 0) == 0 && w.size() > 7) c.balanceRounds = std::atoi(w.c_str() + 7);
    else if (w.rfind("testrays", 0) == 0 && w.size() > 8) c.testRayFactor = std::atoi(w.c_str() + 8);
    else if (w != "0" && w != "-") {
      std::fprintf(stderr, "adaptive_frontier: unknown criterion '%s' in ADAPTIVE_RUNS\n", w.c_str());
      std::exit(2);
    }
    at = end + 1;
  }
  return c;
}

// The defaults (centre tests) at three targets, with transition bricks instead of stitching, that
// without the partly-inside rule and with one balance round, and the coarse grid's second
// differences alone.
std::vector<AdaptiveRun> DefaultRuns() {
  return {{0.6, 0.15, 0.15, {}, ""},
          {0.6, 0.15, 0.3, {}, ""},
          {0.6, 0.15, 0.05, {}, ""},
          {0.6, 0.15, 0.15, CriteriaFrom("transitions"), "transitions"},
          {0.6, 0.15, 0.15, CriteriaFrom("transitions+noinside+balance1"), "transitions+noinside+balance1"},
          {0.6, 0.15, 0.15, CriteriaFrom("notests+curvature"), "notests+curvature"}};
}

// ADAPTIVE_RUNS="coarse:min_spacing:error[:criteria],...", or the defaults.
std::vector<AdaptiveRun> RunsFrom(const char* text) {
  if (!text || !*text) return DefaultRuns();
  std::vector<AdaptiveRun> runs;
  std::string all = text;
  for (size_t at = 0; at < all.size();) {
    const size_t end = std::min(all.find(',', at), all.size());
    const std::string run = all.substr(at, end - at);
    at = end + 1;
    AdaptiveRun r{};
    char words[256] = "";
    if (std::sscanf(run.c_str(), "%lf:%lf:%lf:%255s", &r.coarse, &r.minSpacing, &r.error, words) < 3) continue;  // "none": no runs
    r.words = words;
    if (r.words == "0" || r.words == "-") r.words.clear();
    if (r.words == "1") r.words = "surfaces";
    r.criteria = CriteriaFrom(r.words);
    runs.push_back(r);
  }
  return runs;
}

// Numbers separated by commas or colons, from the environment (to try other grids), or `fallback`.
std::vector<double> NumbersFrom(const char* variable, std::vector<double> fallback) {
  const char* text = std::getenv(variable);
  if (!text || !*text) return fallback;
  std::vector<double> v;
  for (char* end = nullptr; *text; text = *end ? end + 1 : end) {
    const double x = std::strtod(text, &end);
    if (end == text) break;  // "none": no grids
    v.push_back(x);
  }
  return v;
}

// The distance from p to the nearest surface along 128 directions (a Fibonacci sphere).
double Clearance(const RayTracer& tracer, const Vec3& p) {
  double nearest = 1e30;
  const int n = 128;
  for (int k = 0; k < n; ++k) {
    const double z = 1 - (2 * k + 1.0) / n, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2.399963229728653 * k;
    const RayHit h = tracer.Intersect(p, Vec3(r * std::cos(phi), z, r * std::sin(phi)), 0, 1e30);
    if (h.hit) nearest = std::min(nearest, h.t);
  }
  return nearest;
}

}  // namespace

int main(int argc, char** argv) {
  const int points = argc > 1 ? std::atoi(argv[1]) : 150;
  const int referenceRays = argc > 2 ? std::atoi(argv[2]) : 16384;
  const int rays = argc > 3 ? std::atoi(argv[3]) : 4096;
  const double exclude = argc > 4 ? std::atof(argv[4]) : 0.05;
  const double clearance = argc > 5 ? std::atof(argv[5]) : 0.15;
  const std::string only = argc > 6 ? argv[6] : "room,flat";
  const double resolvedError = argc > 7 ? std::atof(argv[7]) : 0.15;
  // ADAPTIVE_UNIFORM="0.6,0.4": the uniform grids' spacings instead.
  const std::vector<double> uniform = NumbersFrom("ADAPTIVE_UNIFORM", {0.6, 0.4, 0.3, 0.2});
  std::vector<Scenario> scenarios;
  scenarios.push_back({"room", testing::ExampleRoom(), {-1.8, 0.2, -2.3}, {1.8, 2.8, 2.3}, uniform});
  scenarios.push_back({"flat", testing::WindowedFlat(), {0.3, 0.2, 0.3}, {6.7, 2.6, 4.7}, uniform});
  const std::vector<AdaptiveRun> runs = RunsFrom(std::getenv("ADAPTIVE_RUNS"));
  std::printf(
      "scene,placement,target,probes_stored,probes_baked,rays,points,median_error,p95_error,worst_error,clear_points,clear_p95_error,"
      "clear_worst_error,resolved_points,resolved_p95_error,resolved_worst_error,median_noise,seconds,runtime_bytes,probes_interpolated\n");
  for (Scenario& sc : scenarios) {
    if (only.find(sc.name) == std::string::npos) continue;
    const testing::SkyWorld w(std::move(sc.scene), Environment(Vec3{1.0, 1.1, 1.3}, {0, 0, 0}));
    // The reference points, in the volume, out of the furniture.
    std::mt19937_64 rng(11);
    std::vector<Vec3> at;
    for (int n = 0; n < points; ++n) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(sc.lo[k], sc.hi[k])(rng);
      at.push_back(p);
    }
    ProbeBakeSettings ref;
    ref.rays = referenceRays;
    ref.seed = 77;
    const auto reference = BakeProbes(w.world, {ProbeSet::Points(at)}, ref).sets[0];
    std::vector<char> clear, kept;
    std::vector<double> distance;
    for (size_t n = 0; n < at.size(); ++n) {
      const double c = distance.emplace_back(Clearance(w.tracer, at[n]));
      clear.push_back(c >= clearance);
      kept.push_back(c >= exclude && reference[n].valid && reference[n].backFaceFraction == 0);
    }
    std::vector<double> referenceNoise;
    for (const BakedProbe& p : reference) referenceNoise.push_back(1.63 * p.noise);
    std::fprintf(stderr, "%s: %zu of %d points kept, reference median irradiance noise %.4f\n", sc.name.c_str(),
                 size_t(std::count(kept.begin(), kept.end(), 1)), points, Quantile(referenceNoise, 0.5));
    // Per point, whether the densest uniform grid (baked first) resolves it: its error there is
    // within RESOLVED (the points it misses lie on steps no lattice of that spacing follows).
    const double densest = sc.uniform.empty() ? 0.0 : *std::min_element(sc.uniform.begin(), sc.uniform.end());
    std::vector<char> resolved(at.size(), 0);
    ProbeBakeSettings s;
    s.rays = rays;
    auto report = [&](const std::string& placement, double target, const AdaptiveProbeSet& a, size_t baked, uint64_t cast, double seconds) {
      std::vector<double> errors, clearErrors, resolvedErrors, noise;
      for (const BakedProbe& p : a.probes)
        if (p.valid && p.cast > 0) noise.push_back(1.63 * p.noise);
      for (size_t n = 0; n < at.size(); ++n)
        if (kept[n]) {
          errors.push_back(IrradianceRelativeError(SampleAdaptive(a, at[n]), reference[n].sh));
          if (placement == "uniform" && target == densest) resolved[n] = errors.back() <= resolvedError;
          if (std::getenv("ADAPTIVE_DUMP")) {  // per point, to see where the error is: also the level of its indirection cell
            const auto cells = a.IndirectionCells();
            int c[3];
            for (int k = 0; k < 3; ++k) c[k] = std::clamp(int((at[n][k] - a.min[k]) / (a.max[k] - a.min[k]) * cells[k]), 0, cells[k] - 1);
            std::fprintf(stderr, "point,%s,%g,%.3f,%.3f,%.3f,%.3f,%.4f,%d,%d\n", placement.c_str(), target, at[n].x, at[n].y, at[n].z, distance[n],
                         errors.back(), int(resolved[n]), int(a.level[a.IndirectionIndex(c[0], c[1], c[2])]));
          }
          if (clear[n]) clearErrors.push_back(errors.back());
          if (resolved[n]) resolvedErrors.push_back(errors.back());
        }
      size_t stored = 0;  // distinct positions: what a grid of the same probes would hold
      std::vector<std::array<double, 3>> unique;
      for (const BakedProbe& p : a.probes) unique.push_back({p.requested.x, p.requested.y, p.requested.z});
      std::sort(unique.begin(), unique.end());
      stored = size_t(std::unique(unique.begin(), unique.end()) - unique.begin());
      std::vector<std::array<double, 3>> interpolated;  // distinct positions not baked (transition bricks)
      for (const BakedProbe& p : a.probes)
        if (p.cast == 0) interpolated.push_back({p.requested.x, p.requested.y, p.requested.z});
      std::sort(interpolated.begin(), interpolated.end());
      const size_t notBaked = size_t(std::unique(interpolated.begin(), interpolated.end()) - interpolated.begin());
      const size_t bytes = placement == "uniform" ? stored * size_t(s.coeffs) * 12 : a.probes.size() * size_t(s.coeffs) * 12 + a.level.size() * 8;
      std::printf("%s,%s,%g,%zu,%zu,%llu,%zu,%.4f,%.4f,%.4f,%zu,%.4f,%.4f,%zu,%.4f,%.4f,%.4f,%.2f,%zu,%zu\n", sc.name.c_str(), placement.c_str(),
                  target, stored, baked, (unsigned long long)cast, errors.size(), Quantile(errors, 0.5), Quantile(errors, 0.95),
                  Quantile(errors, 1.0), clearErrors.size(), Quantile(clearErrors, 0.95), Quantile(clearErrors, 1.0), resolvedErrors.size(),
                  Quantile(resolvedErrors, 0.95), Quantile(resolvedErrors, 1.0), Quantile(noise, 0.5), seconds, bytes, notBaked);
      std::fflush(stdout);
    };
    std::sort(sc.uniform.begin(), sc.uniform.end());  // the densest first: it says which points are resolved
    for (double spacing : sc.uniform) {
      const ProbeSet grid = ProbeSet::GridWithSpacing(sc.lo, sc.hi, spacing);
      const auto t0 = std::chrono::steady_clock::now();
      const ProbeBakeResult r = BakeProbes(w.world, {grid}, s);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      report("uniform", spacing, UniformAsAdaptive(grid, r.sets[0]), grid.Count(), r.rays, seconds);
    }
    for (const AdaptiveRun& run : runs) {
      const ProbeSet coarse = ProbeSet::GridWithSpacing(sc.lo, sc.hi, run.coarse);
      const double error = run.error;
      const auto t0 = std::chrono::steady_clock::now();
      const AdaptiveProbeSet a = BakeAdaptiveProbes(w.world, coarse, error, run.minSpacing, s, {}, run.criteria);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char name[320];
      std::snprintf(name, sizeof name, "adaptive %.1f m to %.2f m%s%s", run.coarse, run.minSpacing, run.words.empty() ? "" : " ", run.words.c_str());
      report(name, error, a, a.baked + a.tests, a.rays, seconds);
      std::fprintf(stderr, "%s, adaptive %g: bricks at levels 0..%d:", sc.name.c_str(), error, a.maxLevel);
      for (int l = 0; l <= a.maxLevel; ++l) std::fprintf(stderr, " %zu", a.bricksAtLevel[l]);
      std::fprintf(stderr,
                   "; worst test error %.3f; %zu probes in bricks, %zu only tests, %zu stitched, %zu indirection cells; sub-cells refined: %zu "
                   "partly inside, %zu crossed by a surface, %zu by their tests, %zu by curvature; %zu transition bricks, %zu probes interpolated\n",
                   a.worstTestError, a.baked, a.tests, a.stitched, a.level.size(), a.refinedInvalid, a.refinedGeometry, a.refinedError,
                   a.refinedCurvature, a.transitions, a.interpolated);
    }
  }
  return 0;
}
