#pragma once
// Everything a trace of a glTF scene needs, loaded once: the scene, the environment (map or
// colour, plus ambient), the lights with the description's per-light settings and cookies, and
// the Embree scene. Shared by `probes` and `capture`.
#include <memory>
#include <string>
#include <vector>

#include "probebake/transport/integrator.h"
#include "probebake/formats/bake_description.h"
#include "probebake/formats/gltf_scene.h"

namespace probebake {

// Marks every file such a trace reads (the scene with the buffers and images its URIs name, the
// environment map, the cookies) as an input that no output may replace (formats/atomic_file.h).
void ProtectBakeInputs(const std::string& scenePath, const BakeDescription& description);

class LoadedBakeWorld {
 public:
  LoadedBakeWorld(const std::string& scenePath, const BakeDescription& description);
  LoadedBakeWorld(const LoadedBakeWorld&) = delete;
  LoadedBakeWorld& operator=(const LoadedBakeWorld&) = delete;

  const BakeWorld& World() const { return world_; }
  const Scene& GetScene() const { return loaded_.scene; }
  const std::vector<std::string>& Warnings() const { return warnings_; }
  void SceneBounds(Vec3& lo, Vec3& hi) const { loaded_.scene.Bounds(lo, hi); }

 private:
  LoadedScene loaded_;
  std::vector<std::string> warnings_;
  Environment environment_;
  std::vector<MaterialTexture> cookies_;  // BakeLight::cookie points into it: reserved up front
  std::unique_ptr<RayTracer> tracer_;
  BakeWorld world_;
};

}  // namespace probebake
