#include "formats/probe_job.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "bake/capture.h"
#include "formats/atomic_file.h"
#include "formats/bake_limits.h"
#include "formats/bake_world.h"
#include "formats/env_map_file.h"
#include "formats/gltf_scene.h"
#include "formats/image_file.h"
#include "formats/probe_file.h"
#include "formats/probe_preview.h"
#include "formats/probe_textures.h"
#include "image/sanitize.h"
#include "trace/ray_tracer.h"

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
  if (!b.environmentMap.empty()) {
    j["environment"] = {{"map", b.environmentMap}, {"intensity", b.environmentIntensity}, {"rotation", b.environmentRotation}};
  } else {
    j["environment"] = {{"color", {b.environmentColor.x, b.environmentColor.y, b.environmentColor.z}}};
  }
  j["ambient"] = {b.ambient.x, b.ambient.y, b.ambient.z};
  return j.dump();
}

}  // namespace

uint64_t ProbeBakeMemoryEstimate(uint64_t probes, int coeffs) {
  // The baked probe records, the binary's coefficients and the JSON's per-probe lines.
  return probes * (sizeof(BakedProbe) + uint64_t(coeffs) * 12 + 160);
}

ProbeJobReport RunProbeJob(const ProbeJobSpec& spec) {
  const BakeDescription& b = spec.bake;
  if (b.sets.empty()) throw UsageError("no probes to bake: give --points, --grid, or a bake description with \"probes\"");
  uint64_t probes = 0;
  for (const ProbeSet& s : b.sets) probes += s.Count();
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
    std::snprintf(msg, sizeof msg, "%llu probes need about %.1f GB while baking, more than half of this machine's %.1f GB; bake fewer or coarser sets",
                  (unsigned long long)probes, need / 1e9, have / 1e9);
    throw Error(msg);
  }
  if (b.probe.rays < 4) throw UsageError("--rays must be at least 4");
  if (std::filesystem::path(spec.outputPath).extension() != ".json")
    throw UsageError("cannot write '" + spec.outputPath + "': the probe file's name must end in .json");
  ProtectBakeInputs(spec.scenePath, b);
  // Fail on a missing or read-only folder, or an output that is an input, before baking.
  for (const std::string& path : {spec.outputPath, ProbeBinaryPath(spec.outputPath)}) const AtomicFile writable(path);
  if (!spec.previewPath.empty()) {
    if (!ImageFormatFromPath(spec.previewPath) || IsTextureFormat(*ImageFormatFromPath(spec.previewPath)))
      throw UsageError("cannot write '" + spec.previewPath + "': the preview is an image (.exr .hdr .png .tif .jpg)");
    const AtomicFile writable(spec.previewPath);
  }

  ProbeJobReport report;
  const LoadedBakeWorld loaded(spec.scenePath, b);
  report.warnings = loaded.Warnings();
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
  const BakeWorld& world = loaded.World();

  std::atomic<size_t> done{0};
  std::atomic<uint64_t> rays{0};
  const auto t0 = std::chrono::steady_clock::now();
  const ProbeBakeResult result = BakeProbes(world, b.sets, b.probe, [&](uint64_t cast) {
    const size_t d = ++done;
    const uint64_t r = rays += cast;
    if (spec.progress) spec.progress(d, probes, r);
  });
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
                   (b.sets[s].name.empty() ? "" : " ('" + b.sets[s].name + "')") + " " + std::to_string(inSet);
    black += inSet;
  }
  if (black)
    report.warnings.push_back(std::to_string(black) + " of " + std::to_string(report.probes) + " probes of '" + spec.scenePath +
                              "' are exactly black (L0 = 0: no light reaches them): " + blackSets +
                              "; is the sky blocked (a single-sided surface around the scene absorbs from behind) or the scene unlit?");

  OutputBatch outputs;  // every file of the run renamed into place together, at the end
  // Checked before anything is written: a coefficient past float range would be stored as Inf.
  for (size_t s = 0; s < result.sets.size(); ++s)
    for (size_t k = 0; k < result.sets[s].size(); ++k) {
      const BakedProbe& p = result.sets[s][k];
      for (int i = 0; i < b.probe.coeffs; ++i)
        for (int c = 0; c < 3; ++c)
          if (!std::isfinite(p.sh.c[i][c]) || std::abs(p.sh.c[i][c]) > 3e38)
            throw Error("cannot bake '" + spec.scenePath + "': probe " + std::to_string(k) + " of set " + std::to_string(s) +
                        " has a coefficient that is not a finite 32-bit float; the environment, the ambient or a light is too bright");
    }
  ProbeFileContents contents;
  contents.sets = b.sets;
  contents.result = &result;
  contents.coeffs = b.probe.coeffs;
  contents.convention = b.convention;
  contents.settingsJson = SettingsJson(b, spec.scenePath);
  if (spec.store) {
    // Tiles: octahedral maps on a near-square grid of probes, cube probes one row each (+X −X +Y −Y +Z −Z).
    const int n = spec.storeSize;
    const bool cube = *spec.store == Layout::Cube;
    const int cols = cube ? 1 : int(std::ceil(std::sqrt(double(report.probes))));
    const int rows = cube ? int(report.probes) : int((report.probes + cols - 1) / cols);
    Image atlas((cube ? 6 : cols) * n, rows * n);
    size_t p = 0;
    for (const auto& set : result.sets)
      for (const BakedProbe& probe : set) {
        const EnvMap m = CaptureMap(world, probe.position, *spec.store, n, n, spec.storeSamples, StreamSeed(b.probe.seed, p, 0x6d617073ull));
        for (int f = 0; f < m.FaceCount(); ++f)
          atlas.Paste(m.faces[f], cube ? f * n : int(p % cols) * n, (cube ? int(p) : int(p / cols)) * n);
        ++p;
      }
    const std::filesystem::path out(spec.outputPath);
    ProbeMapsInfo info;
    info.file = (out.parent_path() / (out.stem().string() + "_maps.exr")).string();
    info.layout = LayoutName(*spec.store);
    info.size = n;
    info.arrangement = cube ? "probe p in row p: its six faces +X -X +Y -Y +Z -Z left to right, each size x size"
                            : "probe p at column p % " + std::to_string(cols) + ", row p / " + std::to_string(cols) + ", each size x size";
    AtomicFile file(info.file);
    ImageWriteOptions o;
    o.exrPixelType = ExrPixelType::Half;
    WriteImage(file.TempPath(), atlas, o, ImageFormat::Exr);
    file.Commit();
    contents.maps = info;
  }
  if (spec.ktx2) {
    contents.textures = ProbeTextureFiles(spec.outputPath, b.sets, b.probe.coeffs);
    WriteProbeTextures(contents.textures, b.sets, result, b.convention);  // before the JSON that names them
  }
  report.written = WriteProbeFiles(spec.outputPath, contents);
  if (contents.maps) report.written.push_back(contents.maps->file);
  for (const ProbeTextureFile& t : contents.textures) report.written.push_back(t.path);
  if (!spec.previewPath.empty()) report.written.push_back(WriteProbePreview(spec.previewPath, b.sets, result));
  outputs.Commit();
  return report;
}

}  // namespace probebake
