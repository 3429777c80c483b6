#pragma once
// The flags `probes` and `capture` share: the bake description, and the glTF scene, environment,
// ambient, bounces and seed that override it.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "probebake/core/math.h"
#include "probebake/formats/bake_description.h"

namespace probebake::cli {

struct SceneLightFlags {
  std::string bake, sky, skyFrom, skyColor, ambient, scene, exclude;
  bool excludeGiven = false;  // --exclude, even with an empty list (refused)
  bool doubleSided = false;
  double skyIntensity = NAN, skyRotation = NAN;  // NaN: not given
  int bounces = -1;                              // −1: not given
  long long seed = -1;
};

void AddSceneLightFlags(CLI::App& sub, SceneLightFlags& flags);
// The description of --bake (defaults without it) with the flags applied over it.
BakeDescription DescriptionWithFlags(const SceneLightFlags& flags);

// "a,b,c" with exactly `count` numbers, or a UsageError naming the flag.
std::vector<double> ParseNumbers(const std::string& text, const std::string& flag, size_t count);
Vec3 ParseVec3(const std::string& text, const std::string& flag);

}  // namespace probebake::cli
