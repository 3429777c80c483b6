#pragma once
// What a ray that leaves the scene sees: an environment map in any layout (times an intensity,
// turned by a yaw about +Y) or a constant colour, plus the bake's ambient light (a constant
// colour from every direction, blocked by geometry like the sky). Importance-sampled in
// proportion to luminance × texel solid angle: a texel by its CDF, then a point uniform in the
// texel's pixel square, so pdf(d) = P(texel) / J(d) with J = dω/dA at d.
#include <optional>
#include <vector>

#include "sphere/env_map.h"

namespace probebake {

class Environment {
 public:
  Environment() = default;  // black
  // A map (read and sanitised by the caller) times `intensity`, turned by `yawDegrees`, plus ambient.
  Environment(EnvMap map, double intensity, double yawDegrees, const Vec3& ambient);
  // A constant colour (colour + ambient).
  Environment(const Vec3& color, const Vec3& ambient);

  Vec3 Radiance(const Vec3& unitDirection) const;
  bool IsBlack() const { return black_; }

  struct Sample {
    Vec3 direction;
    double pdf = 0;  // per steradian
  };
  // From two uniform numbers; nullopt when the sample fell where the map has no texels.
  std::optional<Sample> Draw(double u1, double u2) const;
  double Pdf(const Vec3& unitDirection) const;

 private:
  Vec3 ToMap(const Vec3& d) const { return {cosYaw_ * d.x - sinYaw_ * d.z, d.y, sinYaw_ * d.x + cosYaw_ * d.z}; }
  Vec3 FromMap(const Vec3& d) const { return {cosYaw_ * d.x + sinYaw_ * d.z, d.y, -sinYaw_ * d.x + cosYaw_ * d.z}; }
  size_t TexelIndex(const TexelPoint& p) const;

  std::optional<EnvMap> map_;
  double intensity_ = 1.0, cosYaw_ = 1.0, sinYaw_ = 0.0;
  Vec3 constant_{0, 0, 0};  // the colour (no map) or the ambient (with a map)
  bool black_ = true;
  std::vector<double> cdf_;         // over every texel of every face, ending at 1
  std::vector<double> probability_; // of each texel
};

}  // namespace probebake
