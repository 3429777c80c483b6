#include "bake/scene_flags.h"

#include <cmath>
#include <sstream>

#include "bake/command.h"
#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/bake_limits.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/formats/input_limits.h"

namespace probebake::cli {

std::vector<double> ParseNumbers(const std::string& text, const std::string& flag, size_t count) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size() || !std::isfinite(v.back())) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw UsageError(flag + " " + text + ": '" + part + "' is not a number");
    }
  }
  if (v.size() != count) throw UsageError(flag + " " + text + ": needs " + std::to_string(count) + " comma-separated numbers");
  return v;
}

Vec3 ParseVec3(const std::string& text, const std::string& flag) {
  const auto v = ParseNumbers(text, flag, 3);
  return {v[0], v[1], v[2]};
}

// r,g,b in nits, each inside limits::kRadiance.
static Vec3 ParseRadiance(const std::string& text, const std::string& flag) {
  const Vec3 v = ParseVec3(text, flag);
  for (int c = 0; c < 3; ++c)
    if (!WithinLimit(v[c], limits::kRadiance)) throw UsageError(flag + " " + text + ": each component " + LimitText(limits::kRadiance) + " (nits)");
  return v;
}

void AddSceneLightFlags(CLI::App& sub, SceneLightFlags& f) {
  sub.add_option("--bake", f.bake, "Bake description (JSON, see probebake-bake(5)); flags override it");
  sub.add_option("--scene", f.scene, "Which of the glTF's scenes, by index or name (default: the file's default scene, else 0)");
  sub.add_option_function<std::string>(
      "--exclude", [&f](const std::string& names) { f.exclude = names, f.excludeGiven = true; },
      "Leave these nodes (with their children) and meshes out, by name: NAME,NAME,...");
  sub.add_flag("--double-sided", f.doubleSided, "Treat every surface as double-sided");
  sub.add_option("--sky", f.sky, "Environment map, any layout convert reads");
  sub.add_option("--sky-from", f.skyFrom, "Layout of a square environment map: mirrorball, angular or octahedral");
  sub.add_option("--sky-intensity", f.skyIntensity, "Multiplies the environment map (default 1)")->check(Within(limits::kSkyIntensity));
  sub.add_option("--sky-rotation", f.skyRotation, "Turns the environment map about +Y, degrees (default 0)")->check(Within(limits::kSkyRotation));
  sub.add_option("--sky-color", f.skyColor, "A constant environment r,g,b (nits) instead of a map");
  sub.add_option("--ambient", f.ambient, "Ambient light r,g,b (nits from every direction, blocked by geometry)");
  sub.add_option("--bounces", f.bounces, "Diffuse reflections between emitter and probe (default 2)")->check(Within(limits::kBounces));
  sub.add_option("--seed", f.seed, "Seed of the ray directions and paths (default 1)")->check(Within(limits::kSeed));
  sub.add_option_function<uint64_t>(
         "--max-triangles", [](const uint64_t& n) { SetMaxTriangles(n); },
         "Most triangles the scene may store (default 2^26 = " + std::to_string(kDefaultMaxTriangles) + ", or $PROBEBAKE_MAX_TRIANGLES)")
      ->check(Between(1, 1.8e19));
  sub.add_flag_function(
      "--allow-outside-uris", [](int64_t) { SetAllowOutsideUris(true); }, "Let the glTF's buffer and image URIs name files outside its folder");
}

BakeDescription DescriptionWithFlags(const SceneLightFlags& f) {
  BakeDescription b;
  if (!f.bake.empty()) {
    b = ReadBakeDescription(f.bake);
    ProtectInput(f.bake);  // no output may replace it
  }
  if (!f.scene.empty()) b.scene = f.scene;
  if (f.excludeGiven) {  // replaces the description's list
    b.exclude.clear();
    for (size_t at = 0; at <= f.exclude.size();) {
      const size_t comma = std::min(f.exclude.find(',', at), f.exclude.size());
      if (comma == at) throw UsageError("--exclude '" + f.exclude + "': an empty name (names are separated by single commas)");
      b.exclude.push_back(f.exclude.substr(at, comma - at));
      at = comma + 1;
    }
  }
  if (f.doubleSided) b.doubleSided = true;
  if (!f.sky.empty()) b.environmentMap = f.sky;
  if (!f.skyFrom.empty()) {
    if (!ParseEnvStorage(f.skyFrom)) throw UsageError("--sky-from " + f.skyFrom + ": unknown layout (known: " + EnvStorageNames() + ")");
    b.environmentLayout = f.skyFrom;
  }
  if (!std::isnan(f.skyIntensity)) b.environmentIntensity = f.skyIntensity;
  if (!std::isnan(f.skyRotation)) b.environmentRotation = f.skyRotation;
  if (!f.skyColor.empty()) {
    b.environmentMap.clear();
    b.environmentColor = ParseRadiance(f.skyColor, "--sky-color");
  }
  if (!f.ambient.empty()) b.ambient = ParseRadiance(f.ambient, "--ambient");
  if (f.bounces >= 0) b.bounces = f.bounces;
  if (f.seed >= 0) b.probe.seed = uint64_t(f.seed);
  return b;
}

}  // namespace probebake::cli
