// RayTracer's batch calls (Embree packets) against its one-ray calls, and the integrator's waves
// of paths against paths traced alone: the bake relies on both giving the same bits.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

#include "probebake/transport/integrator.h"
#include "example_room.h"
#include "scene_builders.h"

namespace probebake {
namespace {

// World-space quads, an alpha-masked quad (its right half cut out) and a box placed twice as
// Embree instances, one placement mirrored: every kind of geometry a packet can meet.
Scene MixedScene() {
  Scene s;
  const int grey = testing::AddMaterial(s, {0.5, 0.5, 0.5});
  testing::AddBox(s, {-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}, grey, false);  // the instanced mesh: triangles 0–11
  for (const Mat4& m : {glm::translate(Mat4(1.0), Vec3{1, 1, 0}), glm::scale(glm::translate(Mat4(1.0), Vec3{-1, 1.5, 0.5}), Vec3{-1, 1, 1})}) {
    MeshInstance i;
    i.firstTriangle = 0;
    i.triangleCount = uint32_t(s.TriangleCount());
    i.toWorld = m;
    s.instances.push_back(i);
  }
  testing::AddBox(s, {-3, 0, -3}, {3, 3, 3}, grey, true);
  const int masked = testing::AddMaterial(s, {0.2, 0.2, 0.2}, {0, 0, 0}, true);
  MaterialTexture t;
  t.width = 2;
  t.height = 1;
  t.rgba = {1, 1, 1, 1, 1, 1, 1, 0};
  s.textures.push_back(t);
  s.materials[masked].baseColorTexture.texture = 0;
  s.materials[masked].alphaMode = AlphaMode::Mask;
  testing::AddQuad(s, {-2, 0.5, -1}, {2, 0.5, -1}, {2, 2.5, -1}, {-2, 2.5, -1}, masked);
  return s;
}

TEST(RayTracer, BatchesAnswerAsOneRayAtATime) {
  const Scene scene = MixedScene();
  const RayTracer tracer(scene);
  Rng rng(7);
  std::vector<RayQuery> rays;
  for (int k = 0; k < 1009; ++k) {  // 63 packets and a lone ray, which goes to Embree by itself
    const Vec3 o{-2.5 + 5 * rng.Uniform(), 0.2 + 2.6 * rng.Uniform(), -2.5 + 5 * rng.Uniform()};
    const double z = 1 - 2 * rng.Uniform(), phi = kTwoPi * rng.Uniform(), r = std::sqrt(1 - z * z);
    rays.push_back({o, {r * std::cos(phi), z, r * std::sin(phi)}, k % 3 == 0 ? 0.5 + 3 * rng.Uniform() : INFINITY});
  }
  std::vector<RayHit> hits(rays.size());
  std::vector<uint8_t> blocked(rays.size());
  tracer.Intersect(rays, hits);
  tracer.Occluded(rays, blocked);
  int instanced = 0, missed = 0, free = 0;
  for (size_t k = 0; k < rays.size(); ++k) {
    const RayHit one = tracer.Intersect(rays[k].origin, rays[k].direction, 0.0, rays[k].tfar);
    ASSERT_EQ(hits[k].hit, one.hit) << "ray " << k;
    EXPECT_EQ(hits[k].t, one.t) << "ray " << k;
    EXPECT_EQ(hits[k].instance, one.instance) << "ray " << k;
    EXPECT_EQ(hits[k].triangle, one.triangle) << "ray " << k;
    EXPECT_EQ(hits[k].u, one.u) << "ray " << k;
    EXPECT_EQ(hits[k].v, one.v) << "ray " << k;
    EXPECT_EQ(bool(blocked[k]), tracer.Occluded(rays[k].origin, rays[k].direction, 0.0, rays[k].tfar)) << "ray " << k;
    EXPECT_EQ(bool(blocked[k]), one.hit) << "ray " << k;
    instanced += one.instance >= 0;
    missed += !one.hit;
    free += !blocked[k];
  }
  // The rays met every case: instances, the far walls, and short rays that reach nothing.
  EXPECT_GT(instanced, 10);
  EXPECT_GT(free, 50);
  EXPECT_EQ(missed, free);
}

TEST(Integrator, PathsTracedTogetherMatchPathsTracedAlone) {
  // The example room with two punctual lights (so the shadow rays sort into four kinds), its
  // lamp panel and a sky through the window. 600 paths from one point span three waves.
  const Scene room = testing::ExampleRoom();
  const RayTracer tracer(room);
  const Environment sky(Vec3{2.0, 2.5, 3.0}, {0.1, 0.1, 0.1});
  const EmitterSampler emitters(room);
  BakeWorld world;
  world.tracer = &tracer;
  world.environment = &sky;
  world.emitters = &emitters;
  world.bounces = 3;
  for (const Light& l : room.lights) world.lights.push_back({l, {}, nullptr});
  Light point;
  point.type = LightType::Point;
  point.position = {1.2, 2.5, 1.5};
  point.intensity = 30;
  world.lights.push_back({point, {}, nullptr});
  const LightSet lights(world.lights, &emitters, room);
  world.lightSet = &lights;
  const Vec3 origin{0.3, 1.4, -0.2};
  const int n = 600;
  std::vector<Vec3> dirs;
  std::vector<Rng> together, alone;
  Rng d(3);
  for (int k = 0; k < n; ++k) {
    const double z = 1 - 2 * d.Uniform(), phi = kTwoPi * d.Uniform(), r = std::sqrt(1 - z * z);
    dirs.push_back({r * std::cos(phi), z, r * std::sin(phi)});
    together.emplace_back(StreamSeed(11, k));
    alone.emplace_back(StreamSeed(11, k));
  }
  std::vector<ProbeRayResult> results(n);
  TraceProbeRays(world, origin, dirs, together, results);
  int lit = 0;
  for (int k = 0; k < n; ++k) {
    const ProbeRayResult one = TraceProbeRay(world, origin, dirs[k], alone[k]);
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison): the same bits is the claim
    EXPECT_EQ(std::memcmp(&one.radiance, &results[k].radiance, sizeof(Vec3)), 0) << "path " << k;
    EXPECT_EQ(one.rays, results[k].rays) << "path " << k;
    EXPECT_EQ(one.backFace, results[k].backFace) << "path " << k;
    EXPECT_EQ(one.escaped, results[k].escaped) << "path " << k;
    lit += one.radiance.x > 0;
  }
  EXPECT_GT(lit, n / 2);
  // With the first hits' numbers given (as the probe bake gives them), waves of 256 and waves of
  // one path still give the same bits, and the numbers are used: the radiance differs.
  std::vector<FirstHitUniforms> firstHit(n);
  for (int k = 0; k < n; ++k) firstHit[k] = {d.Uniform(), {d.Uniform(), d.Uniform()}};
  std::vector<Rng> waved, single;
  for (int k = 0; k < n; ++k) {
    waved.emplace_back(StreamSeed(11, k));
    single.emplace_back(StreamSeed(11, k));
  }
  std::vector<ProbeRayResult> given(n), givenSingly(n);
  TraceProbeRays(world, origin, dirs, waved, given, firstHit);
  BakeWorld pathByPath = world;
  pathByPath.wavePaths = 1;
  TraceProbeRays(pathByPath, origin, dirs, single, givenSingly, firstHit);
  int differs = 0;
  for (int k = 0; k < n; ++k) {
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison): the same bits is the claim
    EXPECT_EQ(std::memcmp(&given[k].radiance, &givenSingly[k].radiance, sizeof(Vec3)), 0) << "path " << k;
    EXPECT_EQ(given[k].rays, givenSingly[k].rays) << "path " << k;
    differs += given[k].radiance != results[k].radiance;
  }
  EXPECT_GT(differs, n / 4);
}

TEST(Integrator, CosineDirectionsFromTheSquareHaveDensityCosineOverPi) {
  // A fine grid of the square mapped onto the hemisphere about a tilted normal: every direction a
  // unit vector on the normal's side, and the moments of cos θ those of the density cos θ / π
  // (E[cos] = 2/3, E[cos²] = 1/2, E[sin θ cos φ] = 0 about any tangent).
  const Vec3 n = glm::normalize(Vec3(0.3, -0.8, 0.52));
  const int m = 400;
  double c1 = 0, c2 = 0, tangent = 0;
  const Vec3 t = glm::normalize(glm::cross(n, Vec3(1, 0, 0)));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const Vec3 d = CosineHemisphereFromSquare(n, (i + 0.5) / m, (j + 0.5) / m);
      ASSERT_NEAR(glm::length(d), 1.0, 1e-12);
      const double c = glm::dot(d, n);
      ASSERT_GE(c, 0.0);
      c1 += c;
      c2 += c * c;
      tangent += glm::dot(d, t);
    }
  const double count = double(m) * m;
  EXPECT_NEAR(c1 / count, 2.0 / 3.0, 1e-4);
  EXPECT_NEAR(c2 / count, 0.5, 1e-4);
  EXPECT_NEAR(tangent / count, 0.0, 1e-4);
}

}  // namespace
}  // namespace probebake
