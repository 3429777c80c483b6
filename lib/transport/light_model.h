#pragma once
// The punctual lights of a bake with the per-light settings the bake description adds (the
// lighting model of the lecture notes on top of glTF's):
//   distance falloff  inverse-square (default; glTF's `range` window when the light has a range),
//                     linear (1/d), none, or range: max(min(1 − (d/range)⁴, 1), 0) / d²
//   spot falloff      glTF's: saturate(cos·s + o)² with s = 1/(cos inner − cos outer),
//                     o = −cos outer · s; or a power of the cosine inside the outer cone
//   cookie            a texture projected from a spot along its −Z, filling the outer cone
//   contribution      all (the probe sees the light directly and its bounces) or indirect (only
//                     the bounces: for lights the engine draws at run time)
#include <optional>
#include <string>
#include <vector>

#include "probebake/scene/scene.h"

namespace probebake {

enum class DistanceFalloff : uint8_t { InverseSquare, Linear, None, Range };
enum class SpotFalloff : uint8_t { Gltf, CosinePower };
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

  // Caches what ArriveFrom needs of the light's settings (it runs at every path vertex): the
  // falloff in force, the cone's cosines and glTF's spot scale and offset. BakeProbes calls it.
  void Prepare();
  bool prepared = false;
  DistanceFalloff falloff = DistanceFalloff::InverseSquare;
  double cosInner = 1, cosOuter = 0, tanOuter = 1, spotScale = 1, spotOffset = 0;
};

// The light arriving at x from one light: the direction towards it, the distance to it
// (infinite for directional) and the illuminance it gives a surface facing it (lux, per channel).
struct LightArrival {
  Vec3 towardLight{0, 1, 0};
  double distance = 0;
  Vec3 illuminance{0, 0, 0};
};

LightArrival ArriveFrom(const BakeLight& light, const Vec3& x);

double DistanceAttenuation(DistanceFalloff falloff, double distance, double range);
std::optional<DistanceFalloff> ParseDistanceFalloff(const std::string& name);

}  // namespace probebake
