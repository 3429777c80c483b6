#pragma once
// `probebake probes`: load the scene and what the bake needs beside it (environment map, spot
// cookies), check the bake will fit, bake every probe set, and write the probe file; or, with a
// shard, bake that shard's probes and write a part file, which `probebake merge` joins with the
// others' into the same probe file (MergeProbeParts).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "probebake/transport/coefficient_choice.h"
#include "probebake/core/shard.h"
#include "probebake/formats/bake_description.h"
#include "probebake/formats/inside_geometry.h"
#include "probebake/formats/part_file.h"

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
  std::string descriptionPath;  // --bake, if given: its bytes are part of a shard's batch id
  // Given (--shard, even 0/1): bake only this shard's probes and write a part file to outputPath.
  std::optional<Shard> shard;
  // --coeffs auto: bake with 16 and keep 4, 9 or 16 for the error target (transport/coefficient_choice.h).
  bool autoCoeffs = false;
  double coeffsError = 0.05;
  // Called from worker threads after each probe: probes done, total, rays cast so far.
  std::function<void(size_t done, size_t total, uint64_t rays)> progress;
};

// What the adaptive placement of one set did (the file's "placement" object says the same).
struct AdaptiveSummary {
  size_t set = 0;
  std::string name;
  double error = 0, worstTestError = 0;
  int maxLevel = 0;
  std::vector<size_t> bricksAtLevel;
  size_t untestedAtMaxLevel = 0, baked = 0, tests = 0, stored = 0, stitched = 0;
  size_t indirectionCells = 0;
  size_t runtimeBytes = 0;  // the bricks' float32 coefficients and the indirection grid (level + first, 8 bytes a cell)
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
  std::vector<AdaptiveSummary> adaptive;
  int coeffs = 0;                                     // the coefficients written
  std::vector<CoefficientChoice> coefficientChoices;  // --coeffs auto: per set
  std::vector<InsideGeometryCulprit> culprits;        // the meshes most back-face hits of invalid probes are on
};

ProbeJobReport RunProbeJob(const ProbeJobSpec& spec);

// `merge` of a "probes" batch: shards[k] is shard k's part, the caller having checked that they
// are one batch's and none is missing or short. Fills invalid probes and writes the probe file
// at `outputPath` (and the --ktx2 textures and --preview the bake asked for), byte for byte what
// the one-process bake writes.
ProbeJobReport MergeProbeParts(const std::vector<const PartFile*>& shards, const std::string& outputPath);

// Bytes a bake of `probes` probes needs while it runs, for the refusal before it starts.
uint64_t ProbeBakeMemoryEstimate(uint64_t probes, int coeffs);

}  // namespace probebake
