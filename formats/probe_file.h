#pragma once
// The probe file an engine loads (man page probebake-probes(5)): NAME.json, which describes the
// probe sets and every probe, and NAME.bin, float32 little-endian, probe-major (sets in order,
// each in CONVENTIONS.md grid order: i fastest, then j, then k), then coefficient, then RGB, the
// coefficients in the chosen convention. Both are written to temporaries and renamed into place
// only when both are complete. Nothing in them depends on time or threads: same inputs, same bytes.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "probebake/transport/adaptive_placement.h"
#include "probebake/transport/probe_bake.h"
#include "probebake/formats/probe_textures.h"
#include "probebake/sh/convention.h"

namespace probebake {

// `--store`: every probe's small environment map, tiled into one image.
struct ProbeMapsInfo {
  std::string file, layout, arrangement;
  int size = 0;
};

struct ProbeFileContents {
  std::vector<ProbeSet> sets;
  const ProbeBakeResult* result = nullptr;
  int coeffs = 9;
  ShConvention convention = ShConvention::Raw;
  std::string settingsJson = "{}";         // the bake's settings, a JSON object, recorded as they were
  std::vector<ProbeTextureFile> textures;  // --ktx2 files, listed in the JSON
  std::optional<ProbeMapsInfo> maps;       // --store
  // Sets placed adaptively, by set index: their bricks are the set's probes (result->sets[s]),
  // written as kind "adaptive" with the indirection grid.
  std::map<size_t, const AdaptiveProbeSet*> adaptive;
  std::string coeffsAutoJson;  // --coeffs auto: what it measured, a JSON object (empty: not chosen)
};

// NAME.bin beside NAME.json.
std::string ProbeBinaryPath(const std::string& jsonPath);
// NAME.json must end in .json; returns the paths written (json, bin).
std::vector<std::string> WriteProbeFiles(const std::string& jsonPath, const ProbeFileContents& contents);

inline constexpr int kProbeFileFormatVersion = 1;

}  // namespace probebake
