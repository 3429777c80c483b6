// The light sources (light_source.h) against closed forms: the punctual lights' illuminance and
// power, the falloffs' table, the emitters' pdf against their draws, and a light that is not in
// the library, a sphere light written here as the one class a new light takes and registered by
// LightSet::Add, baked through the integrator against its irradiance.
#include <gtest/gtest.h>

#include "probebake/transport/integrator.h"
#include "probebake/transport/light_directional.h"
#include "probebake/transport/light_point.h"
#include "probebake/transport/light_spot.h"
#include "scene_builders.h"

namespace probebake {
namespace {

using testing::AddMaterial;
using testing::AddQuad;

LightSample SampleAt(const LightSource& light, const Vec3& x, const Vec3& n = {0, 0, 0}) {
  Rng rng(1);
  return light.Sample({x, n}, rng);
}

BakeLight Punctual(LightType type, double intensity) {
  BakeLight l;
  l.light.type = type;
  l.light.intensity = intensity;
  l.light.color = {1.0, 0.5, 0.25};
  l.light.position = {0, 3, 0};
  l.light.direction = {0, -1, 0};
  return l;
}

TEST(LightSource, PointLightFalloffs) {
  // I cd at distance d = 3: I/d² (inverse-square), I/d (linear), I (none), and glTF's range
  // window (1 − (d/range)⁴)/d².
  BakeLight l = Punctual(LightType::Point, 18);
  const double d = 3;
  const std::pair<std::optional<DistanceFalloff>, double> cases[] = {{std::nullopt, 18 / (d * d)},
                                                                     {DistanceFalloff::Linear, 18 / d},
                                                                     {DistanceFalloff::None, 18},
                                                                     {DistanceFalloff::Range, 18 * (1 - 0.0625) / (d * d)}};
  l.light.range = 6;  // only the range falloff reads it
  for (const auto& [falloff, want] : cases) {
    l.settings.falloff = falloff;
    if (!falloff) l.light.range = 0;
    const LightSample s = SampleAt(*MakeLightSource(l, 1), {0, 0, 0});
    EXPECT_TRUE(s.lit);
    EXPECT_NEAR(s.distance, d, 1e-12);
    EXPECT_NEAR(s.towardLight.y, 1, 1e-12);
    EXPECT_NEAR(s.arrival.x, want, 1e-9 * want);
    EXPECT_NEAR(s.arrival.z, 0.25 * want, 1e-9 * want);
    EXPECT_LT(s.shadowDistance, d);
    l.light.range = 6;
  }
  const PointLight point(Punctual(LightType::Point, 18));
  EXPECT_NEAR(point.Power().x, 4 * kPi * 18, 1e-9);
  EXPECT_EQ(point.Pdf({{0, 0, 0}}, {0, 1, 0}), 0.0);
  EXPECT_EQ(point.Kind(), LightKind::Delta);
}

TEST(LightSource, SpotConeAndPower) {
  // glTF's cone: full inside the inner angle, 0 outside the outer; power 2π I ∫ f d(cos θ), for
  // glTF's squared ramp (cos inner − cos outer)/3 + (1 − cos inner), for cos⁰ 1 − cos outer.
  BakeLight l = Punctual(LightType::Spot, 9);
  l.light.innerConeAngle = 0.2;
  l.light.outerConeAngle = 0.5;
  const SpotLight spot(l);
  EXPECT_NEAR(SampleAt(spot, {0, 0, 0}).arrival.x, 1.0, 1e-12);  // on the axis, 3 m away
  EXPECT_FALSE(SampleAt(spot, {3 * std::tan(0.6), 0, 0}).lit);   // outside the outer cone
  const double ci = std::cos(0.2), co = std::cos(0.5);
  EXPECT_NEAR(spot.Power().x, kTwoPi * 9 * ((ci - co) / 3 + (1 - ci)), 1e-6 * spot.Power().x);
  l.settings.spotFalloff = SpotFalloff::CosinePower;
  l.settings.cosinePower = 0;
  EXPECT_NEAR(SpotLight(l).Power().x, kTwoPi * 9 * (1 - co), 1e-9);
  l.settings.contribution = LightContribution::Indirect;
  EXPECT_FALSE(SpotLight(l).SeenByProbes());
}

TEST(LightSource, DirectionalLightEverywhere) {
  const DirectionalLight sun(Punctual(LightType::Directional, 5), 2.0);
  for (const Vec3& x : {Vec3{0, 0, 0}, Vec3{100, -4, 7}}) {
    const LightSample s = SampleAt(sun, x);
    EXPECT_TRUE(s.lit);
    EXPECT_TRUE(std::isinf(s.distance) && std::isinf(s.shadowDistance));
    EXPECT_EQ(s.towardLight, Vec3(0, 1, 0));
    EXPECT_EQ(s.arrival, Vec3(5, 2.5, 1.25));
  }
  EXPECT_NEAR(sun.Power().x, 5 * kPi * 4, 1e-12);
}

TEST(LightFalloff, TableNamesParse) {
  EXPECT_EQ(DistanceFalloffNames(), "inverse-square, linear, none or range");
  EXPECT_EQ(ParseDistanceFalloff("linear"), DistanceFalloff::Linear);
  EXPECT_EQ(ParseDistanceFalloff("range"), DistanceFalloff::Range);
  EXPECT_FALSE(ParseDistanceFalloff("quadratic"));
}

TEST(LightSource, EmittersPdfMatchesTheirDraws) {
  // One emissive quad of Le over a point: each draw's solid-angle pdf, pdfArea·d²/cos, is what
  // Pdf gives its direction; a direction past the quad has none; power is π Le A.
  Scene scene;
  const Vec3 le{2, 1, 0.5};
  AddQuad(scene, {-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}, AddMaterial(scene, {0, 0, 0}, le));  // facing down
  const EmitterSampler emitters(scene);
  const LightSampleContext at{{0.3, 0, 0.1}, {0, 1, 0}};
  Rng rng(7);
  for (int k = 0; k < 200; ++k) {
    const LightSample s = emitters.Sample(at, rng);
    ASSERT_TRUE(s.lit);
    EXPECT_EQ(s.arrival, le);
    const double want = s.pdfAreaD2 / s.cosLight;
    EXPECT_NEAR(emitters.Pdf(at, s.towardLight), want, 1e-9 * want);
  }
  EXPECT_EQ(emitters.Pdf(at, glm::normalize(Vec3{3, 1, 0})), 0.0);
  EXPECT_NEAR(emitters.Power().x, kPi * 2 * 4, 1e-9);
  EXPECT_EQ(emitters.Kind(), LightKind::Surface);
}

// A sphere of radiance L that rays pass through: the whole of a new light. Uniform in the cone it
// subtends, cos θ = 1 − u₁(1 − cos θmax), p = 1 / (2π(1 − cos θmax)) [pbrt-v4, 6.2.4].
class SphereLight final : public LightSource {
 public:
  SphereLight(const Vec3& centre, double radius, const Vec3& radiance)
      : LightSource(LightKind::Invisible, true), centre_(centre), radius_(radius), radiance_(radiance) {}
  LightSample Sample(const LightSampleContext& at, Rng& rng) const override {
    LightSample s;
    const Vec3 toCentre = centre_ - at.position;
    const double d2 = glm::dot(toCentre, toCentre);
    if (!(d2 > radius_ * radius_)) return s;
    const Vec3 axis = toCentre / std::sqrt(d2);
    const double cosMax = std::sqrt(1 - radius_ * radius_ / d2);
    const double cosTheta = 1 - rng.Uniform() * (1 - cosMax), sinTheta = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
    const double phi = kTwoPi * rng.Uniform();
    const Vec3 t = glm::normalize(glm::cross(std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}, axis)), b = glm::cross(axis, t);
    s.towardLight = sinTheta * std::cos(phi) * t + sinTheta * std::sin(phi) * b + cosTheta * axis;
    const double along = glm::dot(s.towardLight, toCentre);
    s.distance = along - std::sqrt(std::max(0.0, along * along - (d2 - radius_ * radius_)));
    s.shadowDistance = s.distance * (1 - 1e-6);
    s.arrival = radiance_;
    s.pdfAreaD2 = 1 / (kTwoPi * (1 - cosMax));  // already per solid angle: over cosLight = 1
    s.lit = true;
    return s;
  }
  double Pdf(const LightSampleContext& at, const Vec3& direction) const override {
    const Vec3 toCentre = centre_ - at.position;
    const double d2 = glm::dot(toCentre, toCentre), cosMax = std::sqrt(1 - radius_ * radius_ / d2);
    return glm::dot(direction, toCentre) / std::sqrt(d2) >= cosMax ? 1 / (kTwoPi * (1 - cosMax)) : 0.0;
  }
  Vec3 Power() const override { return radiance_ * (4 * kPi * kPi * radius_ * radius_); }

 private:
  Vec3 centre_;
  double radius_;
  Vec3 radiance_;
};

TEST(LightSet, ANewLightIsOneClass) {
  // The sphere light of radius r at height h over a floor of albedo ρ, under a black sky: the
  // floor under it gets E = π L sin²θmax = π L r²/h², so a path looking down at it returns ρ L r²/h²
  // (the bounce escapes into the black sky; the sphere is invisible to rays).
  const double rho = 0.7, h = 2, r = 0.5, le = 3;
  Scene scene;
  AddQuad(scene, {-100, 0, 100}, {100, 0, 100}, {100, 0, -100}, {-100, 0, -100}, AddMaterial(scene, {rho, rho, rho}));
  const RayTracer tracer(scene);
  const Environment black;
  LightSet lights({}, nullptr, scene);
  lights.Add(std::make_unique<SphereLight>(Vec3{0, h, 0}, r, Vec3{le, le, le}));
  BakeWorld world;
  world.tracer = &tracer;
  world.environment = &black;
  world.lightSet = &lights;
  world.bounces = 1;
  world.epsilon = 1e-5;
  const int n = 4000;
  const std::vector<Vec3> dirs(n, Vec3{0, -1, 0});
  std::vector<Rng> rngs;
  rngs.reserve(n);
  for (int k = 0; k < n; ++k) rngs.emplace_back(StreamSeed(5, uint64_t(k)));
  std::vector<ProbeRayResult> results(n);
  TraceProbeRays(world, {0, 1, 0}, dirs, rngs, results);
  double mean = 0;
  for (const ProbeRayResult& p : results) mean += p.radiance.x / n;
  const double want = rho * le * r * r / (h * h);
  std::printf("[figure] sphere light over a floor: L %.5f, closed form %.5f\n", mean, want);
  EXPECT_NEAR(mean, want, 0.01 * want);
  // Its pdf is its draws'.
  const LightSampleContext at{{0.2, 0, 0.1}, {0, 1, 0}};
  Rng rng(3);
  const SphereLight& sphere = static_cast<const SphereLight&>(*lights.All()[0]);
  for (int k = 0; k < 20; ++k) {
    const LightSample s = sphere.Sample(at, rng);
    EXPECT_NEAR(sphere.Pdf(at, s.towardLight), s.pdfAreaD2, 1e-9 * s.pdfAreaD2);
  }
}

}  // namespace
}  // namespace probebake
