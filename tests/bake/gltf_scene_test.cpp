// glTF scenes through tinygltf: what the loader keeps, and how it fails.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "probebake/core/error.h"
#include "probebake/formats/gltf_scene.h"
#include "probebake/trace/ray_tracer.h"
#include "gltf_writer.h"
#include "scene_builders.h"
#include "test_support.h"

namespace probebake {
namespace {

Scene TwoMaterialsAndASpot() {
  Scene s;
  const int red = testing::AddMaterial(s, {0.8, 0.1, 0.1});
  const int lamp = testing::AddMaterial(s, {0, 0, 0}, {0, 0, 25}, true);
  s.materials[red].name = "red";
  s.materials[lamp].name = "lamp";
  testing::AddQuad(s, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, red);
  testing::AddQuad(s, {-0.2, 2, -0.2}, {0.2, 2, -0.2}, {0.2, 2, 0.2}, {-0.2, 2, 0.2}, lamp);
  Light l;
  l.name = "spot";
  l.type = LightType::Spot;
  l.intensity = 40;
  l.color = {1, 0.9, 0.8};
  l.position = {0.5, 2.5, -0.25};
  l.direction = glm::normalize(Vec3{0.2, -1, 0.1});
  l.right = glm::normalize(glm::cross(l.direction, Vec3{0, 0, 1}));
  l.innerConeAngle = 0.3;
  l.outerConeAngle = 0.5;
  l.range = 10;
  s.lights.push_back(l);
  return s;
}

TEST(GltfScene, RoundTripsWhatTheBakeNeeds) {
  testing::TempDir dir;
  const Scene want = TwoMaterialsAndASpot();
  testing::WriteGltf(dir / "s.gltf", want);
  const LoadedScene got = LoadGltfScene(dir / "s.gltf");
  EXPECT_TRUE(got.warnings.empty()) << got.warnings[0];
  ASSERT_EQ(got.scene.TriangleCount(), 4u);
  ASSERT_GE(got.scene.materials.size(), 2u);
  EXPECT_NEAR(got.scene.materials[0].baseColor.x, 0.8, 1e-9);
  EXPECT_NEAR(got.scene.materials[1].emissive.z, 25.0, 1e-9);  // factor × KHR_materials_emissive_strength
  EXPECT_TRUE(got.scene.materials[1].doubleSided);
  ASSERT_EQ(got.scene.lights.size(), 1u);
  const Light& l = got.scene.lights[0];
  EXPECT_EQ(l.type, LightType::Spot);
  EXPECT_NEAR(l.intensity, 40, 1e-12);
  EXPECT_NEAR(l.range, 10, 1e-12);
  EXPECT_NEAR(l.outerConeAngle, 0.5, 1e-12);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(l.position[c], want.lights[0].position[c], 1e-9);
    EXPECT_NEAR(l.direction[c], want.lights[0].direction[c], 1e-9);
    EXPECT_NEAR(l.right[c], want.lights[0].right[c], 1e-9);
  }
  // Triangles keep their winding (front faces up for the floor).
  const Vec3 a = got.scene.positions[got.scene.indices[0]], b = got.scene.positions[got.scene.indices[1]],
             c = got.scene.positions[got.scene.indices[2]];
  EXPECT_GT(glm::cross(b - a, c - a).y, 0.0);
}

TEST(GltfScene, NodeTransformsAndMirroring) {
  // A node with translation, rotation and a mirroring scale: positions move, and the winding is
  // turned back so the front face still faces where the mirrored normal points.
  testing::TempDir dir;
  Scene s;
  testing::AddQuad(s, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, testing::AddMaterial(s, {1, 1, 1}));
  std::string text = testing::GltfText(s);
  const std::string key = "\"mesh\": 0";
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + key.size(), ", \"translation\": [0, 5, 0], \"scale\": [1, -1, 1]");
  std::ofstream(dir / "m.gltf") << text;
  const LoadedScene got = LoadGltfScene(dir / "m.gltf");
  const auto& p = got.scene.positions;
  const auto& ix = got.scene.indices;
  EXPECT_NEAR(p[ix[0]].y, 5.0, 1e-9);
  const Vec3 n = glm::cross(p[ix[1]] - p[ix[0]], p[ix[2]] - p[ix[0]]);
  EXPECT_LT(n.y, 0.0);  // the mirrored floor faces down
}

TEST(GltfScene, BadScenesFailWithTheFileAndTheProblem) {
  testing::TempDir dir;
  auto expectError = [](const std::string& path, const std::string& what) {
    try {
      LoadGltfScene(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  expectError(dir / "missing.gltf", "no such file");
  std::ofstream(dir / "x.obj") << "v 0 0 0";
  expectError(dir / "x.obj", "unknown extension");
  std::ofstream(dir / "garbage.gltf") << "{ not json";
  expectError(dir / "garbage.gltf", "cannot read");
  // A buffer shorter than its views say.
  std::string text = testing::GltfText(TwoMaterialsAndASpot());
  const size_t b = text.find("base64,");
  text.erase(b + 7, 40);
  std::ofstream(dir / "short.gltf") << text;
  expectError(dir / "short.gltf", "short.gltf");
  // A buffer in a file that is not there.
  std::string external = testing::GltfText(TwoMaterialsAndASpot());
  const size_t u = external.find("data:application");
  external.replace(u, external.find('"', u) - u, "nothere.bin");
  std::ofstream(dir / "external.gltf") << external;
  expectError(dir / "external.gltf", "external.gltf");
  // A base-colour texture whose image file is not there.
  std::string textured = testing::GltfText(TwoMaterialsAndASpot());
  const size_t pbr = textured.find("\"pbrMetallicRoughness\": {");
  textured.insert(pbr + 26, "\"baseColorTexture\": {\"index\": 0}, ");
  textured.insert(textured.rfind('}'), ", \"images\": [{\"uri\": \"missing.png\"}], \"textures\": [{\"source\": 0}]");
  std::ofstream(dir / "textured.gltf") << textured;
  expectError(dir / "textured.gltf", "image 0 ('missing.png') does not exist");
  std::ofstream(dir / "missing.png") << "not a png";
  expectError(dir / "textured.gltf", "image 0 is not a PNG or JPEG file");  // checked before stb_image allocates
  // No triangles.
  std::ofstream(dir / "empty.gltf") << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})";
  expectError(dir / "empty.gltf", "the scene has no triangles");
}

TEST(GltfScene, AReusedMeshIsStoredOnceAndInstanced) {
  // One floor quad (facing +y, at y = 0) placed by three nodes: as written, lifted by 1, and lifted
  // by 3 with y mirrored (glTF: a negative determinant turns the front face, so it faces −y).
  Scene quad;
  testing::AddQuad(quad, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, testing::AddMaterial(quad, {0.5, 0.5, 0.5}));
  nlohmann::json j = nlohmann::json::parse(testing::GltfText(quad));
  j["nodes"].push_back({{"mesh", 0}, {"translation", {0, 1, 0}}});
  j["nodes"].push_back({{"mesh", 0}, {"translation", {0, 3, 0}}, {"scale", {1, -1, 1}}});
  const size_t n = j["nodes"].size();
  j["scenes"][0]["nodes"].push_back(n - 2);
  j["scenes"][0]["nodes"].push_back(n - 1);
  testing::TempDir dir;
  std::ofstream(dir / "reused.gltf") << j.dump();
  const LoadedScene got = LoadGltfScene(dir / "reused.gltf");
  EXPECT_EQ(got.scene.TriangleCount(), 2u) << "stored once";
  ASSERT_EQ(got.scene.instances.size(), 3u);
  EXPECT_EQ(got.scene.PlacedTriangleCount(), 6u);
  Vec3 lo, hi;
  got.scene.Bounds(lo, hi);
  EXPECT_NEAR(lo.y, 0.0, 1e-12);
  EXPECT_NEAR(hi.y, 3.0, 1e-12);

  const RayTracer tracer(got.scene);
  // Straight down from y = 2: the instance at 1, facing up; from y = 4: the mirrored one at 3,
  // whose front faces down.
  RayHit h = tracer.Intersect({0.2, 2, 0.3}, {0, -1, 0}, 0, INFINITY);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 1.0, 1e-5);
  EXPECT_GE(h.instance, 0);
  EXPECT_NEAR(tracer.GeometricNormal(h).y, 1.0, 1e-9);
  h = tracer.Intersect({0.2, 4, 0.3}, {0, -1, 0}, 0, INFINITY);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 1.0, 1e-5);
  EXPECT_NEAR(tracer.GeometricNormal(h).y, -1.0, 1e-9);
  h = tracer.Intersect({0.2, 0.5, 0.3}, {0, -1, 0}, 0, INFINITY);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 0.5, 1e-5);
  EXPECT_FALSE(tracer.Occluded({3, 0.5, 0}, {0, 1, 0}, 0, INFINITY)) << "beside every placement";
  EXPECT_TRUE(tracer.Occluded({0, 0.5, 0}, {0, 1, 0}, 0, INFINITY));
}

}  // namespace
}  // namespace probebake
