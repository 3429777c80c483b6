#pragma once
// The light sources of a bake, made in one place: each of the scene's lights by its type
// (MakeLightSource, the one switch over LightType), then the emissive triangles, then any light
// the caller adds. The integrator samples them in that order at every path vertex.
//
// A new kind of light is one file with a LightSource (light_source.h): a new glTF light type adds
// its case to MakeLightSource; a light of the caller's own goes in by LightSet::Add.
#include <memory>
#include <optional>
#include <vector>

#include "probebake/transport/emitters.h"
#include "probebake/transport/light_model.h"
#include "probebake/transport/light_source.h"

namespace probebake {

struct BakeWorld;

// sceneRadius: of the scene's bounding sphere (a directional light's power is its flux through it).
std::unique_ptr<LightSource> MakeLightSource(const BakeLight& light, double sceneRadius);

class LightSet {
 public:
  LightSet() = default;
  // `emitters` may be null (emitters found by bounce rays only); it must outlive the set.
  LightSet(const std::vector<BakeLight>& lights, const EmitterSampler* emitters, const Scene& scene);
  void Add(std::unique_ptr<LightSource> light);

  // Every light, in the order the integrator samples them.
  const std::vector<const LightSource*>& All() const { return all_; }

 private:
  std::vector<std::unique_ptr<LightSource>> owned_;
  std::vector<const LightSource*> all_;
};

// What a bake adds to its world before tracing it (BakeProbeShard, CaptureMap): the emissive
// triangles' sampler unless the world has one, and the light set of world.lights and those
// emitters unless the world has one. Holds them for as long as the world is traced.
class WorldLights {
 public:
  explicit WorldLights(BakeWorld& world);
  WorldLights(const WorldLights&) = delete;
  WorldLights& operator=(const WorldLights&) = delete;

 private:
  std::optional<EmitterSampler> emitters_;
  std::optional<LightSet> set_;
};

}  // namespace probebake
