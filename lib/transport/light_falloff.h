#pragma once
// How a punctual light's light thins out, as the bake description names it: with distance (every
// point and spot light) and off a spot's axis. A new falloff is an enumerator and one row of its
// table in light_falloff.cpp (its name, its function); the lights, the parsing of distance
// falloffs and the bake description's message read the table.
//   distance falloff  inverse-square (default; glTF's `range` window when the light has a range),
//                     linear (1/d), none, or range: max(min(1 − (d/range)⁴, 1), 0) / d²
//   spot falloff      glTF's: saturate(cos·s + o)² with s = 1/(cos inner − cos outer),
//                     o = −cos outer · s; or a power of the cosine inside the outer cone
#include <cstdint>
#include <optional>
#include <string>

namespace probebake {

enum class DistanceFalloff : uint8_t { InverseSquare, Linear, None, Range };
enum class SpotFalloff : uint8_t { Gltf, CosinePower };

// A distance falloff's attenuation at distance d (given with 1/d, which the light has already).
using DistanceAttenuationFunction = double (*)(double distance, double inverseDistance, double range);
DistanceAttenuationFunction DistanceAttenuationOf(DistanceFalloff falloff);
std::optional<DistanceFalloff> ParseDistanceFalloff(const std::string& name);
std::string DistanceFalloffNames();  // "inverse-square, linear, none or range": for messages

// A spot's cone: what its falloff needs, computed once per light.
struct SpotCone {
  double cosInner = 1, cosOuter = 0, tanOuter = 1;
  double scale = 1, offset = 0;  // glTF's: s and o above
  double cosinePower = 1;
  SpotCone() = default;
  SpotCone(double innerAngle, double outerAngle, double cosinePower);
};
// The factor at cosine cd from the spot's axis (0 outside the outer cone).
using SpotAttenuationFunction = double (*)(double cosFromAxis, const SpotCone& cone);
SpotAttenuationFunction SpotAttenuationOf(SpotFalloff falloff);

}  // namespace probebake
