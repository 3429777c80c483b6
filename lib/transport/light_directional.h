#pragma once
// glTF's directional light: illuminance E (lux) from one direction, everywhere.
#include "probebake/transport/light_model.h"
#include "probebake/transport/light_source.h"

namespace probebake {

class DirectionalLight final : public LightSource {
 public:
  // sceneRadius: of the scene's bounding sphere, for Power (the light's flux through the scene).
  DirectionalLight(const BakeLight& light, double sceneRadius);
  LightSample Sample(const LightSampleContext& at, Rng& rng) const override;
  double Pdf(const LightSampleContext&, const Vec3&) const override { return 0.0; }
  Vec3 Power() const override;  // E · π r²

 private:
  Vec3 towardLight_, illuminance_;
  double sceneRadius_;
};

}  // namespace probebake
