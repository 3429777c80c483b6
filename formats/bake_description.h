#pragma once
// The bake description (JSON, man page probebake-bake(5)): what glTF lacks for a probe bake.
//   {
//     "probes": [ {"name": "hall", "grid": {"min": [x,y,z], "max": [x,y,z], "counts": [nx,ny,nz]}},
//                 {"grid": {"min": [...], "max": [...], "spacing": 0.5}},
//                 {"points": [[x,y,z], ...]} ],
//     "environment": {"map": "sky.exr", "layout": "...", "intensity": 1.0, "rotation": 0.0} | {"color": [r,g,b]},
//     "ambient": [r,g,b],
//     "lights": {"NAME or *": {"falloff": "inverse-square|linear|none|range",
//                              "spot_falloff": "gltf" | {"cosine_power": p},
//                              "cookie": "cookie.png", "contribution": "all|indirect"}},
//     "rays": 1024, "bounces": 2, "coeffs": 9 | "auto", "coeffs_error": 0.05, "window": "none", "seed": 1,
//     "backface_threshold": 0.25, "relocate": false, "convention": "raw",
//     "noise_target": 0.02, "max_rays": 16384, "cache_rays": 0, "scene": 0 | "NAME",
//     "exclude": ["NODE or MESH name", ...], "double_sided": false
//   }
// Relative paths are relative to the description's folder. Unknown keys are errors (a typo must
// not silently bake with defaults).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "probebake/transport/light_model.h"
#include "probebake/transport/probe_bake.h"
#include "probebake/sh/convention.h"

namespace probebake {

struct LightOverride {
  LightSettings settings;
  std::string cookiePath;
};

struct BakeDescription {
  std::vector<ProbeSet> sets;
  std::string environmentMap;     // empty: a colour
  std::string environmentLayout;  // for a square map: mirrorball, angular or octahedral
  double environmentIntensity = 1.0, environmentRotation = 0.0;
  Vec3 environmentColor{0, 0, 0};
  Vec3 ambient{0, 0, 0};
  std::map<std::string, LightOverride> lights;  // by light name; "*" applies to the rest
  ProbeBakeSettings probe;
  // "coeffs": "auto": bake with 16 and keep 4, 9 or 16 for the target "coeffs_error" (as --coeffs auto).
  bool autoCoeffs = false;
  double coeffsError = 0.05;
  int bounces = 2;
  ShConvention convention = ShConvention::Raw;
  std::string scene;                 // which of the glTF's scenes, by index or name; empty: its default
  std::vector<std::string> exclude;  // nodes (with their children) and meshes left out, by name
  bool doubleSided = false;          // every surface double-sided
};

// Reads a description; errors name the file and the key.
BakeDescription ReadBakeDescription(const std::string& path);

}  // namespace probebake
