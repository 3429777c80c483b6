#pragma once
// A scene's light as the bake sees it: glTF's punctual light with the per-light settings the bake
// description adds (the lighting model of the lecture notes on top of glTF's):
//   distance and spot falloff  light_falloff.h
//   cookie            a texture projected from a spot along its −Z, filling the outer cone
//   contribution      all (the probe sees the light directly and its bounces) or indirect (only
//                     the bounces: for lights the engine draws at run time)
// The light transport samples it as a LightSource (light_source.h), made by MakeLightSource
// (light_set.h).
#include <optional>

#include "probebake/scene/scene.h"
#include "probebake/transport/light_falloff.h"

namespace probebake {

enum class LightContribution : uint8_t { All, Indirect };

struct LightSettings {
  std::optional<DistanceFalloff> falloff;  // unset: inverse-square, or range when the light has one
  SpotFalloff spotFalloff = SpotFalloff::Gltf;
  double cosinePower = 1.0;
  int cookie = -1;  // index into the bake's cookie textures
  LightContribution contribution = LightContribution::All;
};

struct BakeLight {
  Light light;
  LightSettings settings;
  const MaterialTexture* cookie = nullptr;

  // The distance falloff in force.
  DistanceFalloff Falloff() const {
    return settings.falloff ? *settings.falloff : (light.range > 0 ? DistanceFalloff::Range : DistanceFalloff::InverseSquare);
  }
};

}  // namespace probebake
