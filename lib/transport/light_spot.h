#pragma once
// glTF's spot light: a point light inside a cone about its −Z, with the bake description's spot
// and distance falloffs (light_falloff.h) and its cookie, a texture projected along −Z whose
// corners are at ±tan(outer) in the light's own x and y (it fills the outer cone).
#include "probebake/transport/light_falloff.h"
#include "probebake/transport/light_model.h"
#include "probebake/transport/light_source.h"

namespace probebake {

class SpotLight final : public LightSource {
 public:
  explicit SpotLight(const BakeLight& light);
  LightSample Sample(const LightSampleContext& at, Rng& rng) const override;
  double Pdf(const LightSampleContext&, const Vec3&) const override { return 0.0; }
  Vec3 Power() const override;  // 2π I ∫ spot falloff d(cos θ), the cookie left out

 private:
  Light light_;
  SpotCone cone_;
  SpotAttenuationFunction spot_;
  DistanceAttenuationFunction attenuation_;
  const MaterialTexture* cookie_;
};

}  // namespace probebake
