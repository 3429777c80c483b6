// The probe integrator against analytic scenes; each closed form is in its test's comment.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <tbb/global_control.h>

#include <cstdio>

#include "probebake/transport/probe_bake.h"
#include "example_room.h"
#include "point_bake.h"
#include "scene_builders.h"
#include "probebake/sh/basis.h"
#include "probebake/sh/projection.h"

namespace probebake {
namespace {

using sh_constants::kY00;
using testing::AddBox;
using testing::AddMaterial;
using testing::AddQuad;

using World = testing::PointBake;

double CoefficientLuminance(const ShRgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

TEST(ProbeBake, FurnaceGivesTheGeometricSeriesOfBounces) {
  // A closed box whose every surface emits Le and reflects albedo ρ: after B diffuse reflections
  // the radiance everywhere is Le(1 + ρ + … + ρ^B) = Le(1 − ρ^(B+1))/(1 − ρ), the same in every
  // direction, so L_0 = 2√π · that and every other coefficient is 0.
  const double le = 2.0, rho = 0.6;
  World w;
  AddBox(w.scene, {-1, -1, -1}, {1, 1, 1}, AddMaterial(w.scene, {rho, rho, rho}, {le, le, le}), true);
  for (int b : {0, 1, 3}) {
    w.bounces = b;
    ProbeBakeSettings s;
    s.rays = 16384;  // Russian roulette from the second reflection is the only noise
    const BakedProbe p = w.Bake({{0.1, -0.2, 0.3}}, s)[0];
    const double want = 2 * std::sqrt(kPi) * le * (1 - std::pow(rho, b + 1)) / (1 - rho);
    std::printf("[figure] furnace, %d bounces: L_0 %.5f, closed form %.5f\n", b, p.sh.c[0][0], want);
    EXPECT_NEAR(p.sh.c[0][0], want, (b == 0 ? 1e-9 : 0.01) * want) << b;
    for (int i = 1; i < 9; ++i) EXPECT_NEAR(p.sh.c[i][1], 0.0, 0.01 * want) << b << " " << i;
    EXPECT_TRUE(p.valid);
  }
}

TEST(ProbeBake, SkyOverABlackFloor) {
  // Sky radiance Ls above, a black floor below: E(n) = (π/2) Ls (1 + n·up), which has bands 0 and
  // 1 only, so the 9-coefficient irradiance gives it exactly: πLs facing up, 0 down, πLs/2 sideways.
  const double ls = 1.5;
  World w;
  const int black = AddMaterial(w.scene, {0, 0, 0});
  AddQuad(w.scene, {-1e4, 0, 1e4}, {1e4, 0, 1e4}, {1e4, 0, -1e4}, {-1e4, 0, -1e4}, black);
  w.environment = Environment(Vec3{ls, ls, ls}, {0, 0, 0});
  ProbeBakeSettings s;
  s.rays = 4096;
  const BakedProbe p = w.Bake({{0, 1, 0}}, s)[0];
  const ShCoeffs e = RadianceToIrradiance(p.sh);
  for (const Vec3& n : {Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{1, 0, 0}, glm::normalize(Vec3{1, 1, -1})}) {
    const double want = 0.5 * kPi * ls * (1 + n.y);
    EXPECT_NEAR(EvaluateSh(e, n)[0], want, 0.01 * kPi * ls) << n.x << " " << n.y << " " << n.z;
  }
}

TEST(ProbeBake, PointLightOverADiffusePlane) {
  // A point light of I cd at height H over an infinite plane of albedo ρ; the probe at the light
  // (its direct light set to indirect). The plane's radiance is L(r) = (ρ/π) I H / (H² + r²)^(3/2)
  // and the probe sees it over the lower hemisphere: ∫ L dω = 2ρ I H² ∫ r dr / (H² + r²)³ = ρI/(2H²),
  // so L_0 = Y_0 ρ I / (2H²).
  const double intensity = 50, h = 2, rho = 0.8;
  World w;
  AddQuad(w.scene, {-1e3, 0, 1e3}, {1e3, 0, 1e3}, {1e3, 0, -1e3}, {-1e3, 0, -1e3}, AddMaterial(w.scene, {rho, rho, rho}));
  BakeLight l;
  l.light.type = LightType::Point;
  l.light.intensity = intensity;
  l.light.position = {0, h, 0};
  l.settings.contribution = LightContribution::Indirect;
  w.lights.push_back(l);
  w.bounces = 1;
  ProbeBakeSettings s;
  s.rays = 8192;
  const BakedProbe p = w.Bake({{0, h, 0}}, s)[0];
  const double want = kY00 * rho * intensity / (2 * h * h);
  std::printf("[figure] point light over a plane: L_0 %.5f, closed form %.5f\n", p.sh.c[0][0], want);
  EXPECT_NEAR(p.sh.c[0][0], want, 0.01 * want);
}

TEST(ProbeBake, DirectionalLightAndAnOccluder) {
  // A directional light of E lux straight down onto a grey floor, and a roof over one probe. An
  // unshadowed probe adds exactly E · Y_i(up) to what it gets with the light set to indirect; the
  // shadowed one adds nothing (same seed: the same bits), and still sees the bounce.
  const double e = 3.0;
  World w;
  AddQuad(w.scene, {-50, 0, 50}, {50, 0, 50}, {50, 0, -50}, {-50, 0, -50}, AddMaterial(w.scene, {0.5, 0.5, 0.5}));
  AddQuad(w.scene, {-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}, AddMaterial(w.scene, {0, 0, 0}, {0, 0, 0}, true));
  BakeLight l;
  l.light.type = LightType::Directional;
  l.light.intensity = e;
  l.light.direction = {0, -1, 0};
  w.lights.push_back(l);
  const std::vector<Vec3> points = {{0, 1, 0}, {10, 1, 0}};  // under the roof, in the open
  ProbeBakeSettings s;
  s.rays = 512;
  const auto all = w.Bake(points, s);
  w.lights[0].settings.contribution = LightContribution::Indirect;
  const auto indirect = w.Bake(points, s);
  double y[kMaxShCoeffs];
  EvalShBasis({0, 1, 0}, 9, y);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(all[0].sh.c[i][0], indirect[0].sh.c[i][0]) << i;
    EXPECT_NEAR(all[1].sh.c[i][0] - indirect[1].sh.c[i][0], e * y[i], 1e-9) << i;
  }
  EXPECT_GT(all[0].sh.c[0][0], 0.0);  // the bounce from the lit floor around the roof
}

TEST(ProbeBake, SpotConeEdge) {
  // A spot at the origin pointing down, inner 20°, outer 30°: glTF's angular attenuation
  // saturate((cos θ − cos 30°)/(cos 20° − cos 30°))², times I/d². The probes see it as a delta.
  World w;
  AddQuad(w.scene, {-1, -100, 1}, {1, -100, 1}, {1, -100, -1}, {-1, -100, -1}, AddMaterial(w.scene, {0, 0, 0}));
  BakeLight l;
  l.light.type = LightType::Spot;
  l.light.intensity = 100;
  l.light.direction = {0, -1, 0};
  l.light.innerConeAngle = 20 * kPi / 180;
  l.light.outerConeAngle = 30 * kPi / 180;
  w.lights.push_back(l);
  std::vector<Vec3> points;
  const double angles[] = {0, 15, 22, 25, 28, 31, 45};
  for (double a : angles) points.push_back(4.0 * Vec3{std::sin(a * kPi / 180), -std::cos(a * kPi / 180), 0});
  ProbeBakeSettings s;
  s.rays = 16;
  const auto probes = w.Bake(points, s);
  for (size_t k = 0; k < points.size(); ++k) {
    const double c = std::cos(angles[k] * kPi / 180), c20 = std::cos(20 * kPi / 180), c30 = std::cos(30 * kPi / 180);
    const double t = std::clamp((c - c30) / (c20 - c30), 0.0, 1.0);
    EXPECT_NEAR(probes[k].sh.c[0][0], kY00 * 100 / 16 * t * t, 1e-9) << angles[k];
  }
}

TEST(ProbeBake, SpotCookieIsProjectedAlongTheLightsFrame) {
  // A spot pointing down with its right (+X) axis along world +X, and a cookie black on its left
  // half and white on its right: a probe 15° towards +X gets the full delta, one towards −X none,
  // and a cookie of a colour tints the light by it.
  World w;
  AddQuad(w.scene, {-1, -100, 1}, {1, -100, 1}, {1, -100, -1}, {-1, -100, -1}, AddMaterial(w.scene, {0, 0, 0}));
  MaterialTexture cookie;
  cookie.width = 4;
  cookie.height = 1;
  cookie.rgba = {0, 0, 0, 1, 0, 0, 0, 1, 1, 0.5f, 0.25f, 1, 1, 0.5f, 0.25f, 1};  // RGBA: black, black, colour, colour
  BakeLight l;
  l.light.type = LightType::Spot;
  l.light.intensity = 100;
  l.light.direction = {0, -1, 0};
  l.light.right = {1, 0, 0};
  l.light.up = {0, 0, -1};
  l.light.innerConeAngle = 0.5;
  l.light.outerConeAngle = 0.6;
  l.cookie = &cookie;
  w.lights.push_back(l);
  const double a = 15 * kPi / 180;
  ProbeBakeSettings s;
  s.rays = 16;
  const auto probes = w.Bake({4.0 * Vec3{std::sin(a), -std::cos(a), 0}, 4.0 * Vec3{-std::sin(a), -std::cos(a), 0}}, s);
  EXPECT_NEAR(probes[0].sh.c[0][0], kY00 * 100 / 16, 1e-9);
  EXPECT_NEAR(probes[0].sh.c[0][1], kY00 * 100 / 16 * 0.5, 1e-9);
  EXPECT_NEAR(probes[0].sh.c[0][2], kY00 * 100 / 16 * 0.25, 1e-9);
  EXPECT_NEAR(probes[1].sh.c[0][0], 0.0, 1e-12);
}

TEST(ProbeBake, EmissiveQuad) {
  // A square of side 2a emitting Le, seen face-on from distance d on its axis (black elsewhere):
  // it covers Ω = 4 asin(a² / (a² + d²)), so L_0 = Y_0 Le Ω.
  const double a = 0.5, d = 1.0, le = 10;
  World w;
  AddQuad(w.scene, {-a, -a, -d}, {a, -a, -d}, {a, a, -d}, {-a, a, -d}, AddMaterial(w.scene, {0, 0, 0}, {le, le, le}));
  ProbeBakeSettings s;
  s.rays = 16384;
  const BakedProbe p = w.Bake({{0, 0, 0}}, s)[0];
  const double want = kY00 * le * 4 * std::asin(a * a / (a * a + d * d));
  std::printf("[figure] emissive quad: L_0 %.5f, closed form %.5f\n", p.sh.c[0][0], want);
  EXPECT_NEAR(p.sh.c[0][0], want, 0.01 * want);
}

TEST(ProbeBake, AlphaMaskedQuadLetsLightThroughItsCutOut) {
  // A black double-sided quad in front of an emitter, its texture opaque on the half u < 0.5 and
  // cut out (alpha 0 < cutoff 0.5) on the other: the probe sees half the emitter's light.
  const double le = 4;
  auto bake = [&](bool masked) {
    World w;
    AddQuad(w.scene, {-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2}, AddMaterial(w.scene, {0, 0, 0}, {le, le, le}));
    const int blocker = AddMaterial(w.scene, {0, 0, 0}, {0, 0, 0}, true);
    if (masked) {
      MaterialTexture t;
      t.width = 8;
      t.height = 1;
      for (int x = 0; x < 8; ++x) t.rgba.insert(t.rgba.end(), {1, 1, 1, x < 4 ? 1.0f : 0.0f});
      w.scene.textures.push_back(t);
      w.scene.materials[blocker].baseColorTexture.texture = 0;
      w.scene.materials[blocker].alphaMode = AlphaMode::Mask;
    }
    AddQuad(w.scene, {-1.5, -1.5, -1}, {1.5, -1.5, -1}, {1.5, 1.5, -1}, {-1.5, 1.5, -1}, blocker);
    ProbeBakeSettings s;
    s.rays = 16384;
    return w.Bake({{0, 0, 0}}, s)[0].sh.c[0][0];
  };
  World open;
  AddQuad(open.scene, {-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2}, AddMaterial(open.scene, {0, 0, 0}, {le, le, le}));
  ProbeBakeSettings s;
  s.rays = 16384;
  const double full = open.Bake({{0, 0, 0}}, s)[0].sh.c[0][0];
  EXPECT_NEAR(bake(true), 0.5 * full, 0.02 * full);
  EXPECT_NEAR(bake(false), 0.0, 1e-12);
}

TEST(ProbeBake, ProbeInsideABoxIsFlaggedRelocatedOrFilled) {
  // Grid probes at x = 0, 1, 2; a closed box (faces out) of half-size 0.2 around x = 1, under an
  // open sky. The middle probe sees only back faces: invalid. With relocation it moves within
  // half a cell (0.5) outside the box; without, it takes the mean of its two neighbours.
  World w;
  AddBox(w.scene, {0.8, -0.2, -0.2}, {1.2, 0.2, 0.2}, AddMaterial(w.scene, {0.5, 0.5, 0.5}), false);
  w.environment = Environment(Vec3{1, 1, 1}, {0, 0, 0});
  const RayTracer tracer(w.scene);
  BakeWorld bw;
  bw.tracer = &tracer;
  bw.environment = &w.environment;
  const ProbeSet grid = ProbeSet::Grid({0, 0, 0}, {2, 0, 0}, {3, 1, 1});
  ProbeBakeSettings s;
  s.rays = 256;
  const auto plain = BakeProbes(bw, {grid}, s).sets[0];
  EXPECT_TRUE(plain[0].valid);
  EXPECT_FALSE(plain[1].valid);
  EXPECT_TRUE(plain[1].filled);
  EXPECT_DOUBLE_EQ(plain[1].backFaceFraction, 1.0);
  EXPECT_DOUBLE_EQ(plain[1].sh.c[0][0], 0.5 * (plain[0].sh.c[0][0] + plain[2].sh.c[0][0]));
  s.relocate = true;
  const auto moved = BakeProbes(bw, {grid}, s).sets[0];
  EXPECT_TRUE(moved[1].valid);
  EXPECT_TRUE(moved[1].relocated);
  const Vec3 off = moved[1].position - Vec3{1, 0, 0};
  EXPECT_LE(std::max({std::abs(off.x), std::abs(off.y), std::abs(off.z)}), 0.5 + 1e-12);
  EXPECT_GT(std::max({std::abs(off.x), std::abs(off.y), std::abs(off.z)}), 0.2);
  EXPECT_EQ(moved[0].sh.c[0][0], plain[0].sh.c[0][0]);
}

TEST(ProbeBake, IdenticalBitsForAnyThreadCount) {
  World w;
  AddBox(w.scene, {-2, 0, -2}, {2, 3, 2}, AddMaterial(w.scene, {0.7, 0.5, 0.3}), true);
  AddQuad(w.scene, {-0.5, 2.99, -0.5}, {0.5, 2.99, -0.5}, {0.5, 2.99, 0.5}, {-0.5, 2.99, 0.5}, AddMaterial(w.scene, {0, 0, 0}, {20, 20, 20}));
  std::vector<Vec3> points;
  points.reserve(12);
  for (int k = 0; k < 12; ++k) points.push_back({-1.5 + 0.25 * k, 1.0, 0.3});
  ProbeBakeSettings s;
  s.rays = 128;
  s.coeffs = 16;
  const auto a = w.Bake(points, s);
  std::vector<BakedProbe> b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = w.Bake(points, s);
  }
  for (size_t k = 0; k < points.size(); ++k)
    for (int i = 0; i < 16; ++i)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(a[k].sh.c[i][c], b[k].sh.c[i][c]);
}

}  // namespace
}  // namespace probebake

namespace probebake {
namespace {

// The example room lit by a sky colour through its window, its lamp and its spot.
struct LitExampleRoom {
  Scene room = testing::ExampleRoom();
  RayTracer tracer{room};
  Environment sky{Vec3{2.0, 2.5, 3.0}, {0, 0, 0}};
  BakeWorld w;
  LitExampleRoom() {
    w.tracer = &tracer;
    w.environment = &sky;
    for (const Light& l : room.lights) w.lights.push_back({l, {}, nullptr});
  }
};

TEST(ProbeBake, ShErrorFallsAtLeastAsFastAsOneOverRootN) {
  // Error of 9 coefficients against a 65,536-ray reference, RMS over coefficients and channels
  // relative to |L_0|, over four probes; it must fall at least as fast as 1/√N (a Fibonacci set's
  // quasi-Monte Carlo directions do better for what the probe sees directly; the bounces are
  // Monte Carlo).
  const LitExampleRoom lit;
  const BakeWorld& w = lit.w;
  const ProbeSet probes = ProbeSet::Points({{0, 1.5, 0}, {1.5, 1.0, -1.5}, {-1.5, 2.0, 1.8}, {0.8, 0.4, -0.5}});
  ProbeBakeSettings s;
  s.rays = 65536;
  const auto reference = BakeProbes(w, {probes}, s).sets[0];
  std::vector<std::pair<int, double>> errors;
  for (int n : {64, 256, 1024, 4096}) {
    s.rays = n;
    double sum = 0;
    const int seeds = 4;
    for (int seed = 1; seed <= seeds; ++seed) {
      s.seed = uint64_t(seed) * 7919;
      const auto got = BakeProbes(w, {probes}, s).sets[0];
      for (size_t p = 0; p < got.size(); ++p) {
        double e2 = 0;
        for (int i = 0; i < 9; ++i)
          for (int c = 0; c < 3; ++c) e2 += std::pow(got[p].sh.c[i][c] - reference[p].sh.c[i][c], 2);
        sum += std::sqrt(e2 / 27) / std::abs(CoefficientLuminance(reference[p].sh.c[0]));
      }
    }
    errors.push_back({n, sum / (seeds * probes.Count())});
    std::printf("[figure] SH error vs rays: %5d rays per probe: relative RMS error %.4f\n", n, errors.back().second);
  }
  for (size_t k = 1; k < errors.size(); ++k) {
    const double expected = errors[k - 1].second * std::sqrt(double(errors[k - 1].first) / errors[k].first);
    EXPECT_LT(errors[k].second, 1.25 * expected) << errors[k].first << " rays";
  }
}

TEST(ProbeBake, NoiseEstimateTracksTheTrueError) {
  // The noise a probe reports (the spread of L_0's luminance over four interleaved groups of its
  // rays, the part its directions alone fix counted at a quarter: probe_bake.cpp) is what
  // --noise-target compares. Against the true error (RMS over 8 seeds and 6 probes of L_0's
  // luminance against a 65,536-ray reference), at 64, 1024 and 4096 rays and under a noise
  // target from 256 rays, it must be neither optimistic nor too cautious: within 0.7–1.5× (1.09×,
  // 1.04×, 1.21× and 1.26×). The groups' plain spread came out at 1.7× and 1.8× at 1024 and 4096
  // rays (1.75× at 4096 with groups of every fourth point along the curve the directions are
  // sorted by); counting their directions' part at a quarter whatever the rays, 0.64× at 64.
  const LitExampleRoom lit;
  const ProbeSet probes = ProbeSet::Points({{0, 1.5, 0}, {1.5, 1.0, -1.5}, {-1.5, 2.0, 1.8}, {0.8, 0.4, -0.5}, {-1, 1, -2}, {1.5, 2.5, 2}});
  ProbeBakeSettings s;
  s.rays = 65536;
  const auto reference = BakeProbes(lit.w, {probes}, s).sets[0];
  for (int rays : {64, 1024, 4096, 256}) {
    s.rays = rays;
    s.noiseTarget = rays == 256 ? 0.03 : 0.0;  // the probes take 256 to 4096 rays
    double estimated = 0, actual = 0;
    int n = 0;
    for (int seed = 1; seed <= 8; ++seed) {
      s.seed = uint64_t(seed);
      const auto got = BakeProbes(lit.w, {probes}, s).sets[0];
      for (size_t p = 0; p < got.size(); ++p, ++n) {
        estimated += got[p].noise * got[p].noise;
        actual += std::pow(CoefficientLuminance(got[p].sh.c[0]) / CoefficientLuminance(reference[p].sh.c[0]) - 1.0, 2);
      }
    }
    estimated = std::sqrt(estimated / n);
    actual = std::sqrt(actual / n);
    std::printf("[figure] noise estimate %.4f against the true relative error %.4f at %d rays%s (%.2fx)\n", estimated, actual, rays,
                s.noiseTarget > 0 ? " under --noise-target 0.03" : "", estimated / actual);
    EXPECT_GT(estimated, 0.7 * actual) << rays;
    EXPECT_LT(estimated, 1.5 * actual) << rays;
  }
}

TEST(ProbeBake, InstancedMeshesBakeAsTheirFlattenedCopies) {
  // The same scene twice: a lamp (emissive quad) and a grey box, each placed three times, once
  // mirrored, as Embree instances of one stored copy, and as world-space copies (the mirrored one
  // with its winding turned, as the glTF loader flattens it). Same rays and seeds, but float
  // rounding (Embree moves the ray into the instance, not the triangle into the world) sends the
  // odd ray past an edge to another triangle, after which the probe's random stream differs: the
  // two bakes agree within their Monte Carlo noise, which is far below what a misplaced lamp or
  // box would change.
  const Mat4 placements[3] = {glm::translate(Mat4(1.0), Vec3{0, 2, 0}),
                              glm::translate(Mat4(1.0), Vec3{1.5, 0.5, -1}) * glm::rotate(Mat4(1.0), 0.7, Vec3{0, 1, 0}),
                              glm::scale(glm::translate(Mat4(1.0), Vec3{-1.5, 0.3, 0.5}), Vec3{-1, 1, 1})};
  Scene proto;
  const int lamp = AddMaterial(proto, {0, 0, 0}, {8, 7, 6}, true);
  const int grey = AddMaterial(proto, {0.6, 0.6, 0.6});
  AddQuad(proto, {-0.3, 0, -0.3}, {0.3, 0, -0.3}, {0.3, 0, 0.3}, {-0.3, 0, 0.3}, lamp);
  AddBox(proto, {-0.2, -0.4, -0.2}, {0.2, -0.1, 0.2}, grey, false);
  World instanced, flat;
  instanced.scene = proto;
  AddQuad(instanced.scene, {-5, -1, -5}, {-5, -1, 5}, {5, -1, 5}, {5, -1, -5}, grey);  // a floor, in world space
  for (const Mat4& m : placements) {
    MeshInstance i;
    i.firstTriangle = 0;
    i.triangleCount = uint32_t(proto.TriangleCount());
    i.toWorld = m;
    instanced.scene.instances.push_back(i);
  }
  flat.scene.materials = proto.materials;
  AddQuad(flat.scene, {-5, -1, -5}, {-5, -1, 5}, {5, -1, 5}, {5, -1, -5}, grey);
  for (const Mat4& m : placements) {
    const bool mirrored = glm::determinant(glm::dmat3(m)) < 0;
    std::vector<Vec3> p;
    for (const Vec3& v : proto.positions) p.push_back(Vec3(m * glm::dvec4(v, 1.0)));
    for (size_t t = 0; t < proto.TriangleCount(); ++t) {
      std::vector<uint32_t> tri = {proto.indices[3 * t], proto.indices[3 * t + 1], proto.indices[3 * t + 2]};
      if (mirrored) std::swap(tri[1], tri[2]);
      flat.scene.AddMesh(p, proto.uvs, tri, proto.triangleMaterial[t]);
    }
  }
  EXPECT_EQ(instanced.scene.PlacedTriangleCount(), flat.scene.TriangleCount());
  instanced.environment = flat.environment = Environment(Vec3{0.2, 0.3, 0.5}, {0, 0, 0});
  ProbeBakeSettings s;
  s.rays = 8192;
  const std::vector<Vec3> points = {{0, 0.8, 0}, {1.2, 1.2, -0.2}, {-1, 1, 1}, {0.3, -0.6, 0.9}};
  const auto a = instanced.Bake(points, s), b = flat.Bake(points, s);
  for (size_t k = 0; k < points.size(); ++k) {
    const double noise = std::hypot(a[k].noise, b[k].noise) * CoefficientLuminance(b[k].sh.c[0]);
    ASSERT_GT(noise, 0.0);
    EXPECT_LT(noise, 0.03 * CoefficientLuminance(b[k].sh.c[0])) << "too noisy to tell anything apart";
    for (int i = 0; i < 9; ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[k].sh.c[i][c], b[k].sh.c[i][c], 4 * noise) << k << " " << i << " " << c;
  }
  EXPECT_GT(CoefficientLuminance(a[0].sh.c[0]), 0.5) << "the lamp above the first probe lights it";
}

}  // namespace
}  // namespace probebake
