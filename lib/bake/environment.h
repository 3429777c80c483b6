#pragma once
// What a ray that leaves the scene sees: an environment map in any layout (times an intensity,
// turned by a yaw about +Y) or a constant colour, plus the bake's ambient light (a constant
// colour from every direction, blocked by geometry like the sky). Importance-sampled in
// proportion to luminance × texel solid angle of a sampling copy of the map (the map itself up to
// 32k texels, else its footprint reduction to a 256×128 lat-long, whose 512 KB table stays in
// cache: a table of 3 MB left the bake waiting on its misses a quarter of the time): a texel by
// Walker's alias table (O(1)), then a point uniform in the texel's pixel square, so pdf(d) = P(texel) / J(d) with
// J = dω/dA of the sampling copy at d. Radiance is always read from the full map.
#include <algorithm>
#include <optional>
#include <vector>

#include "core/random.h"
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
  // Nullopt when the sample fell where the map has no texels (beyond a disc map's rim). `u` picks
  // the texel; Prefetch(u) first lets the caller hide the table read behind other work (the
  // table misses cache, and the miss was a tenth of a probe bake).
  std::optional<Sample> Draw(double u, Rng& rng) const;
  void Prefetch(double u) const {
    if (!alias_.empty()) __builtin_prefetch(&alias_[std::min(alias_.size() - 1, size_t(u * double(alias_.size())))]);
  }
  double Pdf(const Vec3& unitDirection) const;

 private:
  Vec3 ToMap(const Vec3& d) const { return {cosYaw_ * d.x - sinYaw_ * d.z, d.y, sinYaw_ * d.x + cosYaw_ * d.z}; }
  Vec3 FromMap(const Vec3& d) const { return {cosYaw_ * d.x + sinYaw_ * d.z, d.y, -sinYaw_ * d.x + cosYaw_ * d.z}; }
  static size_t TexelIndex(const EnvMap& m, const TexelPoint& p);

  std::optional<EnvMap> map_, sampling_;
  double intensity_ = 1.0, cosYaw_ = 1.0, sinYaw_ = 0.0;
  Vec3 constant_{0, 0, 0};  // the colour (no map) or the ambient (with a map)
  bool black_ = true;
  struct AliasEntry {  // 16 bytes: one memory read per draw
    float probability;       // of this texel
    float aliasProbability;  // of its alias
    float keep;              // take this texel when u < keep, else the alias
    uint32_t alias;
  };
  std::vector<AliasEntry> alias_;  // per texel of the sampling copy
  // For a lat-long sampling copy: sin and cos of each row's and column's first edge, so a point
  // inside a texel needs only short Taylor series (its offset is under one texel, π/128).
  std::vector<Vec2> rowSinCos_, columnSinCos_;
  double texelTheta_ = 0, texelPhi_ = 0;  // a texel's extent in θ and φ
};

}  // namespace probebake
