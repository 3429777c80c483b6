#include "probebake/transport/light_set.h"

#include <algorithm>

#include "probebake/transport/integrator.h"
#include "probebake/transport/light_directional.h"
#include "probebake/transport/light_point.h"
#include "probebake/transport/light_spot.h"

namespace probebake {
namespace {

double SceneRadius(const Scene& scene) {
  Vec3 lo, hi;
  scene.Bounds(lo, hi);
  const double r = 0.5 * glm::length(hi - lo);
  return std::isfinite(r) ? r : 0.0;  // a scene without triangles
}

}  // namespace

std::unique_ptr<LightSource> MakeLightSource(const BakeLight& light, double sceneRadius) {
  switch (light.light.type) {
    case LightType::Directional: return std::make_unique<DirectionalLight>(light, sceneRadius);
    case LightType::Point: return std::make_unique<PointLight>(light);
    case LightType::Spot: return std::make_unique<SpotLight>(light);
  }
  return nullptr;
}

LightSet::LightSet(const std::vector<BakeLight>& lights, const EmitterSampler* emitters, const Scene& scene) {
  // Only a directional light needs the scene's size (for its power): a pass over every vertex,
  // which a dense scene's bake would otherwise pay each time.
  const bool directional = std::any_of(lights.begin(), lights.end(), [](const BakeLight& l) { return l.light.type == LightType::Directional; });
  const double radius = directional ? SceneRadius(scene) : 0.0;
  for (const BakeLight& l : lights) Add(MakeLightSource(l, radius));
  if (emitters && !emitters->Empty()) all_.push_back(emitters);
}

void LightSet::Add(std::unique_ptr<LightSource> light) {
  all_.push_back(light.get());
  owned_.push_back(std::move(light));
}

WorldLights::WorldLights(BakeWorld& world) {
  if (!world.emitters) world.emitters = &emitters_.emplace(world.tracer->GetScene());
  if (!world.lightSet) world.lightSet = &set_.emplace(world.lights, world.emitters, world.tracer->GetScene());
}

}  // namespace probebake
