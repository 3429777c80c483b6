// Where probe bakes fail in other bakers (README "Speed against accuracy", stability): light
// leaking through a thin wall to a probe beside it, and an emitter close to a probe.
#include <gtest/gtest.h>

#include <cmath>

#include "probebake/transport/probe_bake.h"
#include "point_bake.h"
#include "scene_builders.h"
#include "probebake/sh/basis.h"

namespace probebake {
namespace {

using sh_constants::kY00;
using testing::AddBox;
using testing::AddMaterial;
using testing::AddQuad;

std::vector<BakedProbe> Bake(const Scene& scene, const std::vector<Vec3>& points, int bounces) {
  testing::PointBake bake{scene, Environment(), {}, bounces};  // no sky
  ProbeBakeSettings s;
  s.rays = 1024;
  return bake.Bake(points, s);
}

TEST(ProbeStability, NoLightLeaksThroughAThinWall) {
  // A closed room split at x = 0 by a 1 mm wall that cuts through the room's walls (no gap); only
  // the half x < 0 has a lamp. Probes on the dark side 0.1 mm to 1 cm from the wall can see no
  // path to the lamp: every coefficient must be exactly 0. Their mirror images on the lit side
  // see it (the test is not empty).
  Scene scene;
  const int grey = AddMaterial(scene, {0.5, 0.5, 0.5});
  AddBox(scene, {-2, 0, -2}, {2, 3, 2}, grey, true);
  AddBox(scene, {0, -0.1, -2.1}, {0.001, 3.1, 2.1}, grey, false);
  AddQuad(scene, {-1.5, 2.99, -0.5}, {-0.5, 2.99, -0.5}, {-0.5, 2.99, 0.5}, {-1.5, 2.99, 0.5}, AddMaterial(scene, {0, 0, 0}, {20, 20, 20}, true));
  std::vector<Vec3> points;
  for (double d : {1e-4, 1e-3, 1e-2}) {
    points.push_back({0.001 + d, 1.5, 0.0});
    points.push_back({-d, 1.5, 0.0});
  }
  const std::vector<BakedProbe> probes = Bake(scene, points, 3);
  for (size_t k = 0; k < points.size(); k += 2) {
    for (int i = 0; i < 9; ++i)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(probes[k].sh.c[i][c], 0.0) << "dark-side probe at x = " << points[k].x;
    EXPECT_GT(probes[k + 1].sh.c[0][0], 0.1) << "lit-side probe at x = " << points[k + 1].x;
  }
}

TEST(ProbeStability, EmitterCloseToAProbe) {
  // A square emitter of side 2s at distance h from a probe on its axis, nothing else: L_0 = Le Y_0 Ω
  // with Ω = 4 asin(s² / (s² + h²)), the solid angle of the square. At h = s (Ω = 2π/3) and h = s/10
  // (nearly a hemisphere) the emitter fills much of the sphere; 1024 stratified rays must still
  // give L_0 within 2%, with no 1/r² blow-up near the surface.
  const double s = 0.05, le = 10;
  for (double h : {0.05, 0.005}) {
    Scene scene;
    AddQuad(scene, {-s, -s, h}, {s, -s, h}, {s, s, h}, {-s, s, h}, AddMaterial(scene, {0, 0, 0}, {le, le, le}, true));
    const double omega = 4 * std::asin(s * s / (s * s + h * h));
    const BakedProbe probe = Bake(scene, {{0, 0, 0}}, 1)[0];
    EXPECT_NEAR(probe.sh.c[0][0], le * kY00 * omega, 0.02 * le * kY00 * omega) << "h = " << h;
  }
}

}  // namespace
}  // namespace probebake
