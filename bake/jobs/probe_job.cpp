#include "bake/jobs/probe_job.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "probebake/core/error.h"
#include "probebake/transport/adaptive_placement.h"
#include "probebake/transport/capture.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/bake_limits.h"
#include "bake/jobs/bake_world.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/formats/file_bytes.h"
#include "probebake/formats/gltf_files.h"
#include "probebake/formats/gltf_scene.h"
#include "probebake/formats/image_file.h"
#include "probebake/formats/inside_geometry.h"
#include "probebake/formats/probe_file.h"
#include "probebake/formats/probe_preview.h"
#include "probebake/formats/probe_textures.h"
#include "probebake/formats/texture_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/trace/ray_tracer.h"

namespace probebake {
namespace {

std::string SettingsJson(const BakeDescription& b, const std::string& scene) {
  nlohmann::json j;
  j["scene"] = scene;
  if (!b.scene.empty()) j["gltf_scene"] = b.scene;  // --scene, when one was chosen
  j["rays"] = b.probe.rays;
  j["bounces"] = b.bounces;
  j["coeffs"] = b.probe.coeffs;
  j["window"] = ShWindowName(b.probe.window);
  j["seed"] = b.probe.seed;
  j["backface_threshold"] = b.probe.backFaceThreshold;
  j["relocate"] = b.probe.relocate;
  j["noise_target"] = b.probe.noiseTarget;
  j["max_rays"] = b.probe.maxRays > 0 ? b.probe.maxRays : 16 * b.probe.rays;
  j["cache_rays"] = b.probe.cacheRays;
  if (!b.environmentMap.empty()) {
    j["environment"] = {{"map", b.environmentMap}, {"intensity", b.environmentIntensity}, {"rotation", b.environmentRotation}};
  } else {
    j["environment"] = {{"color", {b.environmentColor.x, b.environmentColor.y, b.environmentColor.z}}};
  }
  j["ambient"] = {b.ambient.x, b.ambient.y, b.ambient.z};
  if (!b.exclude.empty()) j["exclude"] = b.exclude;  // they change the scene: part of a shard's batch
  if (b.doubleSided) j["double_sided"] = true;
  return j.dump();
}

// What the probe file needs beside the probes, the same for the one-process bake and merge.
struct ProbeOutputs {
  std::string scenePath, outputPath, previewPath;
  bool ktx2 = false;
  std::vector<ProbeSet> sets;
  int coeffs = 9;
  ShConvention convention = ShConvention::Raw;
  double noiseTarget = 0;
  std::string settingsJson;
  std::string coeffsAutoJson;                          // --coeffs auto's figures
  std::map<size_t, const AdaptiveProbeSet*> adaptive;  // the sets placed adaptively (sets[s] then lists their bricks' probes)
  std::vector<TriangleSource> sources;                 // the scene's, for the names of what puts probes inside geometry
};

ProbeOutputs OutputsOf(const ProbeJobSpec& spec) {
  const BakeDescription& b = spec.bake;
  return {spec.scenePath,
          spec.outputPath,
          spec.previewPath,
          spec.ktx2,
          b.sets,
          b.probe.coeffs,
          b.convention,
          b.probe.noiseTarget,
          SettingsJson(b, spec.scenePath),
          "",
          {},
          {}};
}

// The meshes named in a warning each, at most (the rest are in --json's "inside_geometry").
constexpr size_t kCulpritsWarned = 5;

// The probe counts of the report, the warnings about black probes and about the meshes that put
// probes inside geometry, and the refusal of a
// coefficient past float range (it would be stored as Inf), before anything is written.
void ReviewProbes(const ProbeOutputs& o, const ProbeBakeResult& result, ProbeJobReport& report) {
  report.rays = result.rays;
  report.missedNoiseTarget = result.missedNoiseTarget;
  report.worstNoise = result.worstNoise;
  // Probes exactly black (L_0 = 0 in every channel) saw no light at all: usually a blocked sky
  // (a single-sided shell around the scene absorbs from behind) or no light in the scene.
  std::string blackSets;
  size_t black = 0;
  for (size_t s = 0; s < result.sets.size(); ++s) {
    size_t inSet = 0;
    for (const BakedProbe& p : result.sets[s]) {
      ++report.probes;
      report.invalid += !p.valid;
      report.relocated += p.relocated;
      report.filled += p.filled;
      inSet += p.sh.c[0][0] == 0.0 && p.sh.c[0][1] == 0.0 && p.sh.c[0][2] == 0.0;
    }
    if (inSet)
      blackSets += std::string(blackSets.empty() ? "" : ", ") + "set " + std::to_string(s) +
                   (o.sets[s].name.empty() ? "" : " ('" + o.sets[s].name + "')") + " " + std::to_string(inSet);
    black += inSet;
  }
  report.culprits = InsideGeometryCulprits(result, o.sources);
  for (size_t k = 0; k < report.culprits.size() && k < kCulpritsWarned; ++k)
    report.warnings.push_back(CulpritWarning(report.culprits[k], report.invalid));
  if (black)
    report.warnings.push_back(std::to_string(black) + " of " + std::to_string(report.probes) + " probes of '" + o.scenePath +
                              "' are exactly black (L0 = 0: no light reaches them): " + blackSets +
                              "; is the sky blocked (a single-sided surface around the scene absorbs from behind) or the scene unlit?");
  for (size_t s = 0; s < result.sets.size(); ++s)
    for (size_t k = 0; k < result.sets[s].size(); ++k) {
      const BakedProbe& p = result.sets[s][k];
      for (int i = 0; i < o.coeffs; ++i)
        for (int c = 0; c < 3; ++c)
          if (!std::isfinite(p.sh.c[i][c]) || std::abs(p.sh.c[i][c]) > 3e38)
            throw Error("cannot bake '" + o.scenePath + "': probe " + std::to_string(k) + " of set " + std::to_string(s) +
                        " has a coefficient that is not a finite 32-bit float; the environment, the ambient or a light is too bright");
    }
}

// The --ktx2 textures, the probe file and the preview, into the open OutputBatch.
void WriteProbeOutputs(const ProbeOutputs& o, const ProbeBakeResult& result, std::optional<ProbeMapsInfo> maps, ProbeJobReport& report) {
  ProbeFileContents contents;
  contents.sets = o.sets;
  contents.result = &result;
  contents.coeffs = o.coeffs;
  contents.convention = o.convention;
  contents.settingsJson = o.settingsJson;
  contents.maps = std::move(maps);
  contents.adaptive = o.adaptive;
  contents.coeffsAutoJson = o.coeffsAutoJson;
  if (o.ktx2) {
    contents.textures = ProbeTextureFiles(o.outputPath, o.sets, o.coeffs);
    WriteProbeTextures(contents.textures, o.sets, result, o.convention);  // before the JSON that names them
  }
  report.written = WriteProbeFiles(o.outputPath, contents);
  if (contents.maps) report.written.push_back(contents.maps->file);
  for (const ProbeTextureFile& t : contents.textures) report.written.push_back(t.path);
  if (!o.previewPath.empty()) report.written.push_back(WriteProbePreview(o.previewPath, o.sets, result));
}

// A part's "bake" object: ProbeOutputs as JSON (finite doubles round-trip exactly as numbers).
nlohmann::ordered_json BakeObject(const ProbeOutputs& o) {
  using Json = nlohmann::ordered_json;
  auto vec = [](const Vec3& v) { return Json::array({v.x, v.y, v.z}); };
  Json j;
  j["scene"] = o.scenePath;
  j["settings"] = o.settingsJson;
  j["coeffs"] = o.coeffs;
  j["convention"] = ShConventionName(o.convention);
  j["noise_target"] = o.noiseTarget;
  j["ktx2"] = o.ktx2;
  j["preview"] = o.previewPath;
  j["sets"] = Json::array();
  for (const ProbeSet& set : o.sets) {
    Json js;
    js["name"] = set.name;
    if (set.kind == ProbeSet::Kind::Grid) {
      js["grid"] = {{"min", vec(set.min)}, {"max", vec(set.max)}, {"counts", set.counts}};
    } else {
      js["points"] = Json::array();
      for (const Vec3& q : set.points) js["points"].push_back(vec(q));
    }
    j["sets"].push_back(js);
  }
  return j;
}

ProbeOutputs ParseBakeObject(const std::string& text, const std::string& where) {
  ProbeOutputs o;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    auto vec = [](const nlohmann::json& a) { return Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()); };
    o.scenePath = j.at("scene").get<std::string>();
    o.settingsJson = j.at("settings").get<std::string>();
    o.coeffs = j.at("coeffs").get<int>();
    const auto convention = ParseShConvention(j.at("convention").get<std::string>());
    if (!convention || !IsShCoeffCount(o.coeffs)) throw Error("unknown convention or coefficient count");
    o.convention = *convention;
    o.noiseTarget = j.at("noise_target").get<double>();
    o.ktx2 = j.at("ktx2").get<bool>();
    o.previewPath = j.at("preview").get<std::string>();
    for (const nlohmann::json& js : j.at("sets")) {
      ProbeSet set;
      if (js.contains("grid")) {
        const nlohmann::json& g = js.at("grid");
        std::array<int, 3> counts;
        for (int a = 0; a < 3; ++a) {
          counts[a] = g.at("counts").at(a).get<int>();
          if (counts[a] < 1) throw Error("a grid's counts must be at least 1");
        }
        set = ProbeSet::Grid(vec(g.at("min")), vec(g.at("max")), counts);
      } else {
        std::vector<Vec3> points;
        for (const nlohmann::json& q : js.at("points")) points.push_back(vec(q));
        set = ProbeSet::Points(std::move(points));
      }
      set.name = js.at("name").get<std::string>();
      o.sets.push_back(std::move(set));
    }
    if (!nlohmann::json::parse(o.settingsJson).is_object()) throw Error("\"settings\" is not a JSON object");
  } catch (const std::exception& e) {
    throw Error(where + ": its \"bake\" object is not one probebake wrote (" + e.what() + ")");
  }
  return o;
}

// A shard's batch: the bytes of every file the bake reads (the glTF with its buffers and images,
// the description, the sky, the cookies) and every setting that shapes the probe file. Threads, -q and -v shape nothing, so shards may differ in
// them.
uint64_t BatchId(const ProbeJobSpec& spec, const std::string& bakeObject) {
  const BakeDescription& b = spec.bake;
  auto addFile = [](uint64_t hash, const std::string& path) {
    if (path.empty()) return Fnv1a64("-", hash);
    const std::vector<uint8_t> bytes = ReadFileBytes(path);
    hash = Fnv1a64(std::to_string(bytes.size()) + ":", hash);
    return Fnv1a64(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), hash);
  };
  uint64_t hash = Fnv1a64("probes\n" + bakeObject + "\n" + b.environmentLayout + "\n");
  for (const std::string& file : GltfAssetFiles(spec.scenePath)) hash = addFile(hash, file);
  hash = addFile(hash, spec.descriptionPath);
  hash = addFile(hash, b.environmentMap);
  for (const auto& [name, light] : b.lights) hash = addFile(Fnv1a64(name, hash), light.cookiePath);
  return hash;
}

void WritePart(const ProbeJobSpec& spec, const Shard& shard, const ProbeBakeResult& result, uint64_t probes,
               const std::vector<TriangleSource>& sources) {
  const std::string bake = BakeObject(OutputsOf(spec)).dump();
  PartHeader header{"probes", BatchId(spec, bake), shard.index, shard.count, probes, bake};
  AtomicFile file(spec.outputPath);
  std::ofstream out(file.TempPath(), std::ios::binary);
  if (!out) throw Error("cannot write '" + spec.outputPath + "': " + std::strerror(errno));
  out << PartHeaderLine(header);
  uint64_t t = 0;
  for (const auto& set : result.sets)
    for (const BakedProbe& p : set) {
      if (shard.Holds(t)) {
        const bool named = p.backFaceSource >= 0 && size_t(p.backFaceSource) < sources.size();
        out << PartItemLine({t, "", "", p}, named ? sources[size_t(p.backFaceSource)] : TriangleSource{});
      }
      ++t;
    }
  out.close();
  if (!out) throw Error("cannot write '" + spec.outputPath + "' (disk full?)");
  file.Commit();
}

// The probes of every set.
uint64_t ProbeCount(const std::vector<ProbeSet>& sets) {
  uint64_t probes = 0;
  for (const ProbeSet& s : sets) probes += s.Count();
  return probes;
}

// A bake that would take more than half of this machine's memory is refused before it starts;
// --store's settings are checked with its share.
void CheckProbeMemory(const ProbeJobSpec& spec, uint64_t probes) {
  const BakeDescription& b = spec.bake;
  uint64_t need = ProbeBakeMemoryEstimate(probes, b.probe.coeffs);
  if (spec.store) need += probes * uint64_t(spec.storeSize) * spec.storeSize * (*spec.store == Layout::Cube ? 6 : 1) * 16 * 2;
  if (spec.store && (*spec.store != Layout::Cube && *spec.store != Layout::Octahedral)) throw UsageError("--store must be cube or octahedral");
  if (spec.store && !WithinLimit(spec.storeSize, limits::kStoreSize))
    throw UsageError("--store-size " + std::to_string(spec.storeSize) + ": " + LimitText(limits::kStoreSize));
  if (spec.store && !WithinLimit(spec.storeSamples, limits::kStoreSamples))
    throw UsageError("--store-samples " + std::to_string(spec.storeSamples) + ": " + LimitText(limits::kStoreSamples));
  const uint64_t have = uint64_t(sysconf(_SC_PHYS_PAGES)) * uint64_t(sysconf(_SC_PAGE_SIZE));
  if (need > have / 2) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "%llu probes need about %.1f GB while baking, more than half of this machine's %.1f GB; bake fewer or coarser sets",
                  (unsigned long long)probes, need / 1e9, have / 1e9);
    throw Error(msg);
  }
}

// The sets placed adaptively are baked after the others, round by round; the others' bake
// sees them as empty point lists.
struct AdaptiveSplit {
  std::vector<ProbeSet> regular;
  std::vector<size_t> adaptive;  // the indices of the adaptive sets
};

AdaptiveSplit SplitAdaptiveSets(const BakeDescription& b) {
  std::vector<ProbeSet> regular = b.sets;
  std::vector<size_t> adaptive;
  for (size_t s = 0; s < b.sets.size(); ++s)
    if (b.sets[s].adaptiveError > 0) {
      adaptive.push_back(s);
      regular[s] = ProbeSet::Points({});
    }
  return {std::move(regular), std::move(adaptive)};
}

// What a shard cannot do, and the outputs: each must be writable before baking.
void CheckProbeOutputs(const ProbeJobSpec& spec, bool anyAdaptive) {
  const BakeDescription& b = spec.bake;
  const bool sharded = spec.shard.has_value();
  if (sharded && spec.autoCoeffs)
    throw UsageError("--coeffs auto does not split over shards (it looks at every probe of a set): bake in one process, without --shard");
  if (spec.autoCoeffs && b.probe.coeffs != 16) throw UsageError("--coeffs auto chooses from probes baked with 16 coefficients");
  if (sharded && anyAdaptive)
    throw UsageError("adaptive placement does not split over shards (each round depends on the last): bake it in one process, without --shard");
  if (sharded && spec.store) throw UsageError("--store does not split over shards: bake the probes' maps in one process (without --shard)");
  if (!sharded && std::filesystem::path(spec.outputPath).extension() != ".json")
    throw UsageError("cannot write '" + spec.outputPath + "': the probe file's name must end in .json");
  ProtectBakeInputs(spec.scenePath, b);
  // Fail on a missing or read-only folder, or an output that is an input, before baking (a
  // shard writes only its part: merge writes the rest, maybe elsewhere).
  CheckWritable(spec.outputPath);
  if (!sharded) CheckWritable(ProbeBinaryPath(spec.outputPath));
  if (!spec.previewPath.empty()) {
    if (!ImageFormatFromPath(spec.previewPath) || IsTextureFormat(*ImageFormatFromPath(spec.previewPath)))
      throw UsageError("cannot write '" + spec.previewPath + "': the preview is an image (.exr .hdr .png .tif .jpg)");
    if (!sharded) CheckWritable(spec.previewPath);
  }
}

// The scene's counts for the report, and a warning for each set outside every surface's bounds.
void DescribeScene(const ProbeJobSpec& spec, const LoadedBakeWorld& loaded, ProbeJobReport& report) {
  const BakeDescription& b = spec.bake;
  report.triangles = loaded.GetScene().PlacedTriangleCount();
  report.lights = loaded.GetScene().lights.size();
  report.textures = loaded.GetScene().textures.size();
  for (const MaterialTexture& t : loaded.GetScene().textures) report.textureBytes += t.Bytes();
  Vec3 lo, hi;
  loaded.SceneBounds(lo, hi);
  for (size_t s = 0; s < b.sets.size(); ++s) {
    const ProbeSet& set = b.sets[s];
    bool inside = false;
    for (size_t k = 0; k < set.Count() && !inside; ++k) {
      const Vec3 q = set.Position(k);
      inside = q.x >= lo.x && q.y >= lo.y && q.z >= lo.z && q.x <= hi.x && q.y <= hi.y && q.z <= hi.z;
    }
    if (!inside)
      report.warnings.push_back("probe set " + std::to_string(s) + (set.name.empty() ? "" : " ('" + set.name + "')") +
                                " lies outside the bounds of every surface of '" + spec.scenePath + "', " + BoundsText(lo, hi));
  }
}

// The adaptive sets, each placed and baked round by round into result.sets[s].
std::map<size_t, AdaptiveProbeSet> BakeAdaptiveSets(const BakeWorld& world, const BakeDescription& b, const std::vector<size_t>& adaptive,
                                                    const std::function<void(uint64_t)>& onProbeDone, ProbeBakeResult& result,
                                                    ProbeJobReport& report) {
  std::map<size_t, AdaptiveProbeSet> placed;
  for (size_t s : adaptive) {
    const ProbeSet& set = b.sets[s];
    AdaptiveProbeSet& a = placed[s] = BakeAdaptiveProbes(world, set, set.adaptiveError, set.adaptiveMinSpacing, b.probe, onProbeDone);
    result.sets[s] = a.probes;
    result.rays += a.rays;
    AdaptiveSummary summary{s,       set.name, a.error,         a.worstTestError, a.maxLevel,     {}, a.untestedAtMaxLevel,
                            a.baked, a.tests,  a.probes.size(), a.stitched,       a.level.size(), 0};
    for (int l = 0; l <= a.maxLevel; ++l) summary.bricksAtLevel.push_back(a.bricksAtLevel[l]);
    summary.runtimeBytes = a.probes.size() * size_t(b.probe.coeffs) * 3 * 4 + a.level.size() * 8;
    report.adaptive.push_back(summary);
  }
  return placed;
}

// A shard's report counts only the probes it baked.
void CountShardProbes(const ProbeBakeResult& result, const Shard& shard, ProbeJobReport& report) {
  uint64_t t = 0;
  for (const auto& set : result.sets)
    for (const BakedProbe& p : set)
      if (shard.Holds(t++)) {
        ++report.probes;
        report.invalid += !p.valid;
        report.relocated += p.relocated;
      }
}

// --coeffs auto: per set the coefficients its probes need; every probe keeps the largest count.
void KeepChosenCoefficients(const ProbeJobSpec& spec, ProbeBakeResult& result, ProbeOutputs& outputs, ProbeJobReport& report) {
  // Per set what it needs; the file holds one count for every probe (NAME.bin's shape), the largest.
  nlohmann::ordered_json choices = nlohmann::ordered_json::array();
  int chosen = 4;
  for (size_t s = 0; s < result.sets.size(); ++s) {
    const CoefficientChoice c = ChooseCoefficients(result.sets[s], spec.coeffsError);
    report.coefficientChoices.push_back(c);
    chosen = std::max(chosen, c.coeffs);
    choices.push_back({{"set", s}, {"coeffs", c.coeffs}, {"band2_p95", c.band2}, {"band3_p95", c.band3}, {"noise_median", c.noise}});
  }
  for (auto& set : result.sets)
    for (BakedProbe& p : set) {
      for (int i = chosen; i < p.sh.count; ++i) p.sh.c[i] = {0, 0, 0};
      p.sh.count = chosen;
    }
  outputs.coeffs = report.coeffs = chosen;
  outputs.coeffsAutoJson = nlohmann::ordered_json{
      {"error_target", spec.coeffsError},
      {"measure",
       "per set, the 95th percentile over valid probes of band l's RMS radiance relative to the mean, less 3 sqrt(2l+1) x the probe's noise"},
      {"coeffs", chosen},
      {"sets", choices}}.dump();
}

// --store: every probe's small environment map, tiled into NAME_maps.exr.
ProbeMapsInfo WriteProbeMaps(const ProbeJobSpec& spec, const BakeWorld& world, const ProbeBakeResult& result, size_t probeCount) {
  const BakeDescription& b = spec.bake;
  // Tiles: octahedral maps on a near-square grid of probes, cube probes one row each (+X −X +Y −Y +Z −Z).
  const int n = spec.storeSize;
  const bool cube = *spec.store == Layout::Cube;
  const int cols = cube ? 1 : int(std::ceil(std::sqrt(double(probeCount))));
  const int rows = cube ? int(probeCount) : int((probeCount + cols - 1) / cols);
  Image atlas((cube ? 6 : cols) * n, rows * n);
  size_t p = 0;
  for (const auto& set : result.sets)
    for (const BakedProbe& probe : set) {
      const EnvMap m = CaptureMap(world, probe.position, *spec.store, n, n, spec.storeSamples, StreamSeed(b.probe.seed, p, 0x6d617073ull));
      for (int f = 0; f < m.FaceCount(); ++f) atlas.Paste(m.faces[f], cube ? f * n : int(p % cols) * n, (cube ? int(p) : int(p / cols)) * n);
      ++p;
    }
  const std::filesystem::path out(spec.outputPath);
  ProbeMapsInfo info;
  info.file = (out.parent_path() / (out.stem().string() + "_maps.exr")).string();
  info.layout = LayoutName(*spec.store);
  info.size = n;
  info.arrangement = cube ? "probe p in row p: its six faces +X -X +Y -Y +Z -Z left to right, each size x size"
                          : "probe p at column p % " + std::to_string(cols) + ", row p / " + std::to_string(cols) + ", each size x size";
  ImageWriteOptions o;
  o.exrPixelType = ExrPixelType::Half;
  WriteTextureFile(info.file, SingleImageTexture(std::move(atlas)), o);
  return info;
}

}  // namespace

uint64_t ProbeBakeMemoryEstimate(uint64_t probes, int coeffs) {
  // The baked probe records, the binary's coefficients and the JSON's per-probe lines.
  return probes * (sizeof(BakedProbe) + uint64_t(coeffs) * 12 + 160);
}

ProbeJobReport RunProbeJob(const ProbeJobSpec& spec) {
  const BakeDescription& b = spec.bake;
  if (b.sets.empty()) throw UsageError("no probes to bake: give --points, --grid, or a bake description with \"probes\"");
  const uint64_t probes = ProbeCount(b.sets);
  CheckProbeMemory(spec, probes);
  if (b.probe.rays < 4) throw UsageError("--rays must be at least 4");
  const bool sharded = spec.shard.has_value();
  const auto [regular, adaptive] = SplitAdaptiveSets(b);
  CheckProbeOutputs(spec, !adaptive.empty());
  const Shard shard = spec.shard.value_or(Shard{});

  ProbeJobReport report;
  const LoadedBakeWorld loaded(spec.scenePath, b);
  report.warnings = loaded.Warnings();
  DescribeScene(spec, loaded, report);
  const BakeWorld& world = loaded.World();

  std::atomic<size_t> done{0};
  std::atomic<uint64_t> rays{0};
  size_t baking = 0;  // the probes this process bakes
  for (uint64_t t = 0; t < probes; ++t) baking += shard.Holds(t);
  const auto t0 = std::chrono::steady_clock::now();
  auto onProbeDone = [&](uint64_t cast) {
    const size_t d = ++done;
    const uint64_t r = rays += cast;
    if (spec.progress) spec.progress(d, std::max(d, baking), r);  // an adaptive set's count is known only at its end
  };
  ProbeBakeResult result = BakeProbeShard(world, regular, b.probe, shard, onProbeDone);
  std::map<size_t, AdaptiveProbeSet> placed;
  if (!sharded) {
    FinishProbeBake(regular, b.probe, result);
    placed = BakeAdaptiveSets(world, b, adaptive, onProbeDone, result, report);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (sharded) {
    WritePart(spec, shard, result, probes, loaded.GetScene().sources);
    report.written = {spec.outputPath};
    report.rays = result.rays;
    CountShardProbes(result, shard, report);
    return report;
  }
  ProbeOutputs outputs = OutputsOf(spec);
  outputs.sources = loaded.GetScene().sources;
  report.coeffs = b.probe.coeffs;
  if (spec.autoCoeffs) KeepChosenCoefficients(spec, result, outputs, report);
  for (auto& [s, a] : placed) {
    std::vector<Vec3> positions;
    for (const BakedProbe& p : a.probes) positions.push_back(p.position);
    outputs.sets[s] = ProbeSet::Points(std::move(positions));
    outputs.sets[s].name = b.sets[s].name;
    outputs.adaptive[s] = &a;
  }
  ReviewProbes(outputs, result, report);

  OutputBatch batch;  // every file of the run renamed into place together, at the end
  std::optional<ProbeMapsInfo> maps;
  if (spec.store) maps = WriteProbeMaps(spec, world, result, report.probes);
  WriteProbeOutputs(outputs, result, maps, report);
  batch.Commit();
  return report;
}

ProbeJobReport MergeProbeParts(const std::vector<const PartFile*>& shards, const std::string& outputPath) {
  const PartFile& first = *shards.at(0);
  ProbeOutputs o = ParseBakeObject(first.header.bake, "'" + first.path + "'");
  o.outputPath = outputPath;
  if (std::filesystem::path(outputPath).extension() != ".json")
    throw UsageError("cannot write '" + outputPath + "': the probe file's name must end in .json");
  for (const std::string& path : {outputPath, ProbeBinaryPath(outputPath)}) CheckWritable(path);
  uint64_t total = 0;
  for (const ProbeSet& set : o.sets) total += set.Count();
  if (total != first.header.items)
    throw Error("'" + first.path + "': its sets hold " + std::to_string(total) + " probes, not the " + std::to_string(first.header.items) +
                " its header counts");
  ProbeBakeResult result;
  const uint64_t n = shards.size();
  uint64_t t = 0;
  for (const ProbeSet& set : o.sets) {
    std::vector<BakedProbe>& probes = result.sets.emplace_back();
    probes.reserve(set.Count());
    for (size_t k = 0; k < set.Count(); ++k, ++t) {
      const PartFile& part = *shards[t % n];
      const PartItem& item = part.items.at(t / n);
      if (item.index != t || !item.probe || item.probe->sh.count != o.coeffs)
        throw Error("'" + part.path + "': probe " + std::to_string(item.index) + " is not one of this bake's " + std::to_string(o.coeffs) +
                    "-coefficient probes in order");
      probes.push_back(*item.probe);
      if (const int32_t source = item.probe->backFaceSource; source >= 0) {
        if (size_t(source) >= o.sources.size()) o.sources.resize(size_t(source) + 1);
        o.sources[size_t(source)] = part.sources.at(size_t(source));
      }
    }
  }
  ProbeBakeSettings settings;
  settings.coeffs = o.coeffs;
  settings.noiseTarget = o.noiseTarget;
  FinishProbeBake(o.sets, settings, result);
  ProbeJobReport report;
  ReviewProbes(o, result, report);
  OutputBatch batch;
  WriteProbeOutputs(o, result, std::nullopt, report);
  batch.Commit();
  return report;
}

}  // namespace probebake
