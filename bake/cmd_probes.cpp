// probebake probes SCENE -o NAME.json: bake light probes of a glTF scene with Embree.
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>

#include "bake/command.h"
#include "bake/enum_flags.h"
#include "bake/forward.h"
#include "bake/point_list_flag.h"
#include "bake/scene_flags.h"
#include "bake/shard_flag.h"
#include "probebake/core/error.h"
#include "probebake/formats/bake_description.h"
#ifndef PROBEBAKE_FORWARD_BAKE
#include "bake/jobs/probe_job.h"
#endif

namespace probebake::cli {
namespace {

struct ProbesFlags {
  std::string scene, output, preview, points, grid, window, convention, store, shard;
  int storeSize = 16, storeSamples = 16;
  double spacing = 0, backfaceThreshold = -1, noiseTarget = -1;  // −1: not given
  double error = 0, minSpacing = 0;                              // 0: not given
  bool adaptive = false;
  int rays = 0, maxRays = 0, cacheRays = -1;  // cacheRays −1: not given
  std::string coeffs;
  bool relocate = false, ktx2 = false;
  SceneLightFlags lighting;
  CommonFlags common;
};

#ifndef PROBEBAKE_FORWARD_BAKE
// --grid MINX,MINY,MINZ:MAXX,MAXY,MAXZ[:NX,NY,NZ]; without counts, --spacing sets them.
ProbeSet ParseGrid(const std::string& text, double spacing) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ':')) parts.push_back(part);
  if (parts.size() != 2 && parts.size() != 3) throw UsageError("--grid " + text + ": give MIN:MAX:COUNTS, e.g. 0,0,0:4,3,5:5,4,6");
  const Vec3 lo = ParseVec3(parts[0], "--grid"), hi = ParseVec3(parts[1], "--grid");
  CheckPosition(lo, "--grid " + text);
  CheckPosition(hi, "--grid " + text);
  for (int a = 0; a < 3; ++a)
    if (hi[a] < lo[a]) throw UsageError("--grid " + text + ": max is below min on axis " + std::string(1, "xyz"[a]));
  if (parts.size() == 3) {
    const auto c = ParseNumbers(parts[2], "--grid", 3);
    std::array<int, 3> counts;
    for (int a = 0; a < 3; ++a) {
      if (c[a] < 1 || c[a] > (1 << 20) || c[a] != std::floor(c[a])) throw UsageError("--grid " + text + ": counts must be whole numbers from 1");
      counts[a] = int(c[a]);
    }
    return ProbeSet::Grid(lo, hi, counts);
  }
  if (spacing <= 0) throw UsageError("--grid " + text + ": give counts (MIN:MAX:COUNTS) or --spacing");
  return ProbeSet::GridWithSpacing(lo, hi, spacing);
}

// Flags add probe sets to the description's and override its settings.
void ApplyProbeSettingFlags(const ProbesFlags& f, ProbeJobSpec& spec) {
  BakeDescription& b = spec.bake;
  if (!f.points.empty()) b.sets.push_back(ProbeSet::Points(ParsePointList(f.points)));
  if (!f.grid.empty()) b.sets.push_back(ParseGrid(f.grid, f.spacing));
  if (f.rays) b.probe.rays = f.rays;
  if (f.noiseTarget >= 0) b.probe.noiseTarget = f.noiseTarget;
  if (f.maxRays) b.probe.maxRays = f.maxRays;
  if (f.cacheRays >= 0) b.probe.cacheRays = f.cacheRays;
  if (f.coeffs == "auto" || (f.coeffs.empty() && b.autoCoeffs)) {  // the flag, or the description's "coeffs": "auto"
    spec.autoCoeffs = true;
    spec.coeffsError = f.error > 0 ? f.error : b.coeffsError;
    b.probe.coeffs = 16;
  } else if (!f.coeffs.empty()) {
    if (f.coeffs != "9" && f.coeffs != "16") throw UsageError("--coeffs " + f.coeffs + ": must be 9, 16 or auto");
    b.probe.coeffs = std::stoi(f.coeffs);
  }
  if (!f.window.empty()) b.probe.window = WindowFlag(f.window);
  if (!f.convention.empty()) b.convention = ConventionFlag(f.convention);
  if (f.backfaceThreshold >= 0) b.probe.backFaceThreshold = f.backfaceThreshold;
  if (f.relocate) b.probe.relocate = true;
}

// --adaptive turns every grid into the coarse level of an adaptive set (the description's keep
// their own targets unless --error or --min-spacing is given).
void ApplyAdaptiveFlags(const ProbesFlags& f, bool autoCoeffs, BakeDescription& b) {
  if (f.error > 0 && !f.adaptive && !autoCoeffs) throw UsageError("--error is the target of --adaptive and --coeffs auto: give one of them too");
  if (f.minSpacing > 0 && !f.adaptive) throw UsageError("--min-spacing is a limit of --adaptive: give it too");
  if (!f.adaptive) return;
  bool any = false;
  for (ProbeSet& set : b.sets) {
    if (set.kind != ProbeSet::Kind::Grid) continue;
    if (set.counts[0] < 2 || set.counts[1] < 2 || set.counts[2] < 2)
      throw UsageError("--adaptive needs grids of at least 2 probes along every axis (their cells are the coarse level)");
    if (f.error > 0 || set.adaptiveError <= 0) set.adaptiveError = f.error > 0 ? f.error : 0.05;
    if (f.minSpacing > 0) set.adaptiveMinSpacing = f.minSpacing;
    any = true;
  }
  if (!any) throw UsageError("--adaptive needs a grid: give --grid or a bake description with one");
}

ProbeJobSpec SpecFromFlags(const ProbesFlags& f) {
  ProbeJobSpec spec;
  spec.scenePath = f.scene;
  spec.outputPath = f.output;
  spec.previewPath = f.preview;
  spec.ktx2 = f.ktx2;
  if (!f.shard.empty()) spec.shard = ParseShard(f.shard);
  spec.descriptionPath = f.lighting.bake;
  if (!f.store.empty()) {
    if (f.store != "cube" && f.store != "octahedral") throw UsageError("--store " + f.store + ": must be cube or octahedral");
    spec.store = *ParseLayout(f.store);
  }
  spec.storeSize = f.storeSize;
  spec.storeSamples = f.storeSamples;
  spec.bake = DescriptionWithFlags(f.lighting);
  ApplyProbeSettingFlags(f, spec);
  ApplyAdaptiveFlags(f, spec.autoCoeffs, spec.bake);
  return spec;
}

// Progress for a person at a terminal: probes done, rays per second, time left. The returned
// callback keeps its own clock and lock.
std::function<void(size_t, size_t, uint64_t)> TerminalProgress() {
  struct State {
    std::mutex printing;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last = start;
  };
  auto state = std::make_shared<State>();
  return [state](size_t done, size_t total, uint64_t rays) {
    std::lock_guard<std::mutex> lock(state->printing);
    const auto now = std::chrono::steady_clock::now();
    if (done != total && now - state->last < std::chrono::milliseconds(200)) return;
    state->last = now;
    const double s = std::chrono::duration<double>(now - state->start).count();
    std::fprintf(stderr, "\r\033[Kprobebake probes: %zu of %zu probes, %.2f Mrays/s, %.0f s left", done, total, rays / std::max(s, 1e-9) / 1e6,
                 s / done * (total - done));
    std::fflush(stderr);
  };
}

void WarnAboutResult(const ProbesFlags& f, const ProbeJobSpec& spec, const ProbeJobReport& r) {
  const BakeDescription& b = spec.bake;
  for (const std::string& w : r.warnings) Warn("probes", w, f.common);
  WarnHalfClamps("probes", f.common);
  // A shard's invalid probes are filled by merge, which says so.
  if (r.invalid && !spec.shard)
    Warn("probes",
         std::to_string(r.invalid) + " of " + std::to_string(r.probes) + " probes are inside geometry and were filled from their neighbours" +
             (b.probe.relocate ? "" : " (--relocate moves them)"),
         f.common);
  if (r.missedNoiseTarget) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "%zu of %zu probes missed --noise-target %g at --max-rays %d (worst noise %.3g); raise --max-rays",
                  r.missedNoiseTarget, r.probes, b.probe.noiseTarget, b.probe.maxRays > 0 ? b.probe.maxRays : 16 * b.probe.rays, r.worstNoise);
    Warn("probes", msg, f.common);
  }
}

// Every automatic choice, with the error it reached (stderr, unless --quiet).
void PrintAutomaticChoices(const ProbeJobSpec& spec, const ProbeJobReport& r) {
  for (const AdaptiveSummary& a : r.adaptive) {
    std::string levels;
    for (size_t l = 0; l < a.bricksAtLevel.size(); ++l)
      levels += (l ? ", " : "") + std::to_string(a.bricksAtLevel[l]) + " at level " + std::to_string(l);
    char msg[1024];
    std::snprintf(msg, sizeof msg,
                  "probebake probes: set %zu%s adaptive: error target %g, worst tested error %.4g; bricks %s (%zu at the finest level, untested); "
                  "%zu probes in bricks and %zu baked only as tests, %zu stored (shared face probes repeated), %zu stitched to coarser bricks; "
                  "%zu indirection cells; %.1f KiB at runtime\n",
                  a.set, a.name.empty() ? "" : (" ('" + a.name + "')").c_str(), a.error, a.worstTestError, levels.c_str(), a.untestedAtMaxLevel,
                  a.baked, a.tests, a.stored, a.stitched, a.indirectionCells, a.runtimeBytes / 1024.0);
    std::fputs(msg, stderr);
  }
  if (spec.autoCoeffs) {
    std::string sets;
    for (size_t s = 0; s < r.coefficientChoices.size(); ++s) {
      const CoefficientChoice& c = r.coefficientChoices[s];
      char part[200];
      std::snprintf(part, sizeof part, "%sset %zu needs %d (band 2 adds %.3g, band 3 %.3g beyond noise %.3g)", s ? "; " : "", s, c.coeffs, c.band2,
                    c.band3, c.noise);
      sets += part;
    }
    std::fprintf(stderr, "probebake probes: --coeffs auto: %d coefficients for error %g: %s\n", r.coeffs, spec.coeffsError, sets.c_str());
  }
}

// --json: the whole report as one object on stdout.
nlohmann::json ReportAsJson(const ProbeJobSpec& spec, const ProbeJobReport& r) {
  nlohmann::json j;
  j["written"] = r.written;
  j["coeffs"] = r.coeffs;
  if (spec.autoCoeffs) {
    j["coeffs_auto"] = nlohmann::json::array();
    for (const CoefficientChoice& c : r.coefficientChoices)
      j["coeffs_auto"].push_back({{"coeffs", c.coeffs}, {"band2_p95", c.band2}, {"band3_p95", c.band3}, {"noise_median", c.noise}});
  }
  if (!r.adaptive.empty()) {
    j["adaptive"] = nlohmann::json::array();
    for (const AdaptiveSummary& a : r.adaptive)
      j["adaptive"].push_back({{"set", a.set},
                               {"name", a.name},
                               {"error_target", a.error},
                               {"worst_test_error", a.worstTestError},
                               {"max_level", a.maxLevel},
                               {"bricks_at_level", a.bricksAtLevel},
                               {"untested_at_max_level", a.untestedAtMaxLevel},
                               {"probes_baked", a.baked},
                               {"test_probes", a.tests},
                               {"probes_stored", a.stored},
                               {"stitched", a.stitched},
                               {"indirection_cells", a.indirectionCells},
                               {"runtime_bytes", a.runtimeBytes}});
  }
  j["probes"] = r.probes;
  j["invalid"] = r.invalid;
  j["relocated"] = r.relocated;
  j["inside_geometry"] = nlohmann::json::array();  // the meshes most back-face hits of invalid probes are on
  for (const InsideGeometryCulprit& c : r.culprits)
    j["inside_geometry"].push_back({{"probes", c.probes},
                                    {"mesh", c.source.mesh},
                                    {"mesh_index", c.source.meshIndex},
                                    {"node", c.source.node},
                                    {"node_index", c.source.nodeIndex}});
  j["noise_target_missed"] = r.missedNoiseTarget;
  j["rays"] = r.rays;
  j["seconds"] = r.seconds;
  j["rays_per_second"] = r.rays / std::max(r.seconds, 1e-9);
  return j;
}

int RunProbes(const ProbesFlags& f) {
  const auto threadLimit = LimitThreads(f.common.threads);
  ProbeJobSpec spec = SpecFromFlags(f);
  const bool progress = !f.common.quiet && isatty(STDERR_FILENO);
  if (progress) spec.progress = TerminalProgress();
  const ProbeJobReport r = RunProbeJob(spec);
  if (progress) std::fprintf(stderr, "\n");
  WarnAboutResult(f, spec, r);
  if (!f.common.quiet) PrintAutomaticChoices(spec, r);
  if (f.common.json) {
    std::cout << ReportAsJson(spec, r).dump() << "\n";
  } else if (!f.common.quiet) {
    for (const std::string& file : r.written) std::cout << file << "\n";
    if (f.common.verbose)
      std::cerr << "probebake probes: " << r.probes << " probes (" << r.relocated << " relocated, " << r.invalid << " invalid), " << r.triangles
                << " triangles, " << r.lights << " lights, " << r.textures << " textures (" << (r.textureBytes + 1023) / 1024 << " KiB); " << r.rays
                << " rays in " << r.seconds << " s, " << r.rays / std::max(r.seconds, 1e-9) / 1e6 << " Mrays/s\n";
  }
  return 0;
}

#endif

}  // namespace

Command RegisterProbes(CLI::App& app) {
  auto f = std::make_shared<ProbesFlags>();
  CLI::App* sub = app.add_subcommand("probes", "Bake light probes of a glTF scene to SH coefficients");
  sub->add_option("scene", f->scene, "The glTF scene (.gltf or .glb)")->required();
  sub->add_option("-o,--output", f->output, "The probe file NAME.json (NAME.bin is written beside it), or with --shard the part file")->required();
  sub->add_option("--preview", f->preview, "Also write an image of the probes' irradiance (each grid's middle layer, seen from above)");
  sub->add_option("--points", f->points, "Probes at explicit points: \"x,y,z;x,y,z\"");
  sub->add_option("--grid", f->grid, "A probe grid MIN:MAX:COUNTS, e.g. 0,0,0:4,3,5:5,4,6 (or MIN:MAX with --spacing)");
  sub->add_option("--spacing", f->spacing, "Largest distance between grid neighbours (with --grid MIN:MAX)")->check(Between(1e-9, 1e18));
  AddSceneLightFlags(*sub, f->lighting);
  sub->add_option("--rays", f->rays, "Rays per probe (default 1024)")->check(Within(limits::kRays));
  sub->add_option("--noise-target", f->noiseTarget, "Bake again with twice the rays any probe whose relative noise of L0 exceeds this")
      ->check(Within(limits::kNoiseTarget));
  sub->add_option("--max-rays", f->maxRays, "Most rays per probe under --noise-target (default 16 x --rays)")->check(Within(limits::kMaxRays));
  sub->add_option("--cache-rays", f->cacheRays, "Paths gathered per cell of a surface cache shared by all probes (0, the default: none)")
      ->check(Within(limits::kCacheRays));
  sub->add_option("--coeffs", f->coeffs, "SH coefficients: 9, 16 or auto (4, 9 or 16 from --error; default 9)");
  sub->add_option("--window", f->window, "Window against ringing: none (default), hann, lanczos, auto");
  sub->add_option("--convention", f->convention, "Coefficients as stored for: raw (default), three, filament, unity, godot, babylon, ext-ibl");
  sub->add_option("--backface-threshold", f->backfaceThreshold, "Back-face hit fraction above which a probe is inside geometry (default 0.25)")
      ->check(Within(limits::kBackfaceThreshold));
  sub->add_option("--store", f->store, "Also keep a small environment map per probe: cube or octahedral, tiled into NAME_maps.exr");
  sub->add_option("--store-size", f->storeSize, "Face edge (cube) or side (octahedral) of each probe's map")
      ->capture_default_str()
      ->check(Within(limits::kStoreSize));
  sub->add_option("--store-samples", f->storeSamples, "Rays per texel of each probe's map")
      ->capture_default_str()
      ->check(Within(limits::kStoreSamples));
  sub->add_flag("--ktx2", f->ktx2, "Also write each grid as 3D RGBA16F KTX2 textures, one per coefficient");
  sub->add_flag("--adaptive", f->adaptive,
                "Place probes where the lighting needs them: each grid is the coarse level, refined where interpolation misses --error");
  sub->add_option("--error", f->error, "The error target of --adaptive and --coeffs auto (default 0.05)")->check(Between(1e-6, 10));
  sub->add_option("--min-spacing", f->minSpacing, "Smallest probe spacing --adaptive refines to (default: the grid's spacing / 9)")
      ->check(Between(1e-9, 1e18));
  sub->add_flag("--relocate", f->relocate, "Move probes inside geometry to a valid point within half a cell");
  AddShardFlag(*sub, f->shard, "the probes (probes K, K+N, ... of every set in order)");
  AddCommonFlags(*sub, f->common, true);
#ifdef PROBEBAKE_FORWARD_BAKE
  return {sub, [f] {
            (void)f;
            return RunInBaker();
          }};  // f must outlive parsing: CLI11 writes into it
#else
  return {sub, [f] { return RunProbes(*f); }};
#endif
}

}  // namespace probebake::cli
