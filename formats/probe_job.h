#pragma once
// `probebake probes`: load the scene and what the bake needs beside it (environment map, spot
// cookies), check the bake will fit, bake every probe set, and write the probe file.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "formats/bake_description.h"

namespace probebake {

struct ProbeJobSpec {
  std::string scenePath, outputPath;
  std::string previewPath;  // empty: none
  bool ktx2 = false;        // also each grid as 3D KTX2 textures, one per coefficient
  // --store cube|octahedral: a small environment map per probe beside its coefficients, rendered
  // with `storeSamples` rays per texel and tiled into NAME_maps.exr.
  std::optional<Layout> store;
  int storeSize = 16, storeSamples = 16;
  BakeDescription bake;
  // Called from worker threads after each probe: probes done, total, rays cast so far.
  std::function<void(size_t done, size_t total, uint64_t rays)> progress;
};

struct ProbeJobReport {
  std::vector<std::string> written, warnings;
  size_t probes = 0, invalid = 0, relocated = 0, filled = 0;
  size_t missedNoiseTarget = 0;  // valid probes above --noise-target at --max-rays
  double worstNoise = 0;
  uint64_t rays = 0;
  double seconds = 0;  // of the bake itself (not in the files: they do not depend on time)
  size_t triangles = 0, lights = 0;
  size_t textures = 0, textureBytes = 0;  // the material textures the bake reads, as held in memory
};

ProbeJobReport RunProbeJob(const ProbeJobSpec& spec);

// Bytes a bake of `probes` probes needs while it runs, for the refusal before it starts.
uint64_t ProbeBakeMemoryEstimate(uint64_t probes, int coeffs);

}  // namespace probebake
