#include "bake/jobs/bake_world.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/bake_limits.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/formats/gltf_files.h"
#include "probebake/formats/image_file.h"
#include "probebake/image/sanitize.h"

namespace probebake {
namespace {

MaterialTexture ReadCookie(const std::string& path) {
  DecodedImage d = ReadImage(path);
  MaterialTexture t;
  t.width = d.image.Width();
  t.height = d.image.Height();
  t.rgba.assign(d.image.Data(), d.image.Data() + d.image.TexelCount() * 4);
  return t;
}

}  // namespace

void ProtectBakeInputs(const std::string& scenePath, const BakeDescription& b) {
  for (const std::string& f : GltfAssetFiles(scenePath)) ProtectInput(f);
  ProtectInput(b.environmentMap);
  for (const auto& [name, light] : b.lights) ProtectInput(light.cookiePath);
}

LoadedBakeWorld::LoadedBakeWorld(const std::string& scenePath, const BakeDescription& b)
    : loaded_(LoadGltfScene(scenePath, b.scene, SceneEdits{b.exclude, b.doubleSided})) {
  warnings_ = loaded_.warnings;
  const Scene& scene = loaded_.scene;
  if (!b.environmentMap.empty()) {
    EnvReadOptions read;
    if (!b.environmentLayout.empty()) read.from = ParseEnvStorage(b.environmentLayout);
    LoadedEnvMap m = ReadEnvMap(b.environmentMap, read);
    for (const std::string& w : m.warnings) warnings_.push_back(w);
    SanitizeTexels(m.map.faces, b.environmentMap, NanPolicy::Zero, warnings_);
    environment_ = Environment(std::move(m.map), b.environmentIntensity, b.environmentRotation, b.ambient);
  } else {
    environment_ = Environment(b.environmentColor, b.ambient);
  }
  std::map<std::string, bool> used;
  for (const auto& [name, o] : b.lights) used[name] = false;
  cookies_.reserve(scene.lights.size());
  for (const Light& l : scene.lights) {
    // Brighter than this, a bake overflows 32-bit floats into Inf / NaN coefficients.
    const bool finite = std::isfinite(l.intensity) && std::isfinite(l.color.x) && std::isfinite(l.color.y) && std::isfinite(l.color.z);
    if (!finite || std::abs(l.intensity) * std::max({std::abs(l.color.x), std::abs(l.color.y), std::abs(l.color.z)}) > limits::kLightIntensityMax)
      throw Error("cannot bake '" + scenePath + "': light '" + l.name + "' has an intensity of " + std::to_string(l.intensity) +
                  " times its colour, beyond the 1e15 a bake can hold in 32-bit floats");
    BakeLight bl;
    bl.light = l;
    auto it = b.lights.find(l.name);
    if (it == b.lights.end()) it = b.lights.find("*");
    if (it != b.lights.end()) {
      used[it->first] = true;
      bl.settings = it->second.settings;
      if (!it->second.cookiePath.empty()) {
        if (l.type != LightType::Spot) {
          warnings_.push_back("light '" + l.name + "' is not a spot: its cookie is ignored");
        } else {
          cookies_.push_back(ReadCookie(it->second.cookiePath));
          bl.cookie = &cookies_.back();
        }
      }
    }
    world_.lights.push_back(bl);
  }
  for (const auto& [name, u] : used)
    if (!u && name != "*") warnings_.push_back("the bake description names light '" + name + "', which the scene does not have");

  tracer_ = std::make_unique<RayTracer>(scene);
  Vec3 lo, hi;
  scene.Bounds(lo, hi);
  world_.tracer = tracer_.get();
  world_.environment = &environment_;
  world_.bounces = b.bounces;
  world_.epsilon = 1e-5 * std::max(1.0, glm::length(hi - lo));
}

}  // namespace probebake
