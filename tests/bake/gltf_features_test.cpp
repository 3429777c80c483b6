// glTF features of real assets that the loader reads (issue 12): extensionsRequired and
// extensionsUsed, UV sets, KHR_texture_transform, wrap modes, COLOR_0, unlit, strips and fans,
// sparse accessors, the choice among several scenes, GPU instancing, quantized attributes, morph
// targets, skins, spec-gloss and transmission. Each test fails when its feature is ignored.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "probebake/core/error.h"
#include "probebake/formats/gltf_scene.h"
#include "gltf_writer.h"
#include "test_support.h"

namespace probebake {
namespace {

using Json = nlohmann::json;
constexpr int kUbyte = 5121, kUshort = 5123, kFloat = 5126;

// A unit quad in y = 0 facing +y (two triangles), with TEXCOORD_0 = `uv0` and TEXCOORD_1 = `uv1`
// at every corner, so that every point of it reads the texture at one UV.
struct Quad {
  int position, uv0, uv1, indices;
};
Quad AddQuad(testing::GltfBuffer& b, Vec2 uv0 = {0.25, 0.25}, Vec2 uv1 = {0.75, 0.25}) {
  const std::vector<float> p = {0, 0, 0, 0, 0, 1, 1, 0, 1, 1, 0, 0};
  std::vector<float> t0, t1;
  for (int k = 0; k < 4; ++k) t0.insert(t0.end(), {float(uv0.x), float(uv0.y)}), t1.insert(t1.end(), {float(uv1.x), float(uv1.y)});
  const std::vector<uint16_t> idx = {0, 1, 2, 0, 2, 3};
  return {b.Add(p, kFloat, 3), b.Add(t0, kFloat, 2), b.Add(t1, kFloat, 2), b.Add(idx, kUshort, 1)};
}

// One mesh of one quad primitive per material (the quad's triangles 2k and 2k + 1 have material k).
Json QuadPerMaterial(testing::GltfBuffer& b, const Json& materials) {
  const Quad q = AddQuad(b);
  Json prims = Json::array();
  for (size_t m = 0; m < materials.size(); ++m)
    prims.push_back(
        {{"attributes", {{"POSITION", q.position}, {"TEXCOORD_0", q.uv0}, {"TEXCOORD_1", q.uv1}}}, {"indices", q.indices}, {"material", m}});
  Json j = {{"asset", {{"version", "2.0"}}},       {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},        {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", prims}}}}, {"materials", materials}};
  b.Into(j);
  return j;
}

std::string Write(const std::string& path, const Json& j) {
  std::ofstream(path) << j.dump(1);
  return path;
}

// A 2×2 texture: red, green on the top row (v < 0.5), blue, white below (sRGB 0 and 255 decode
// to exactly 0 and 1).
void WriteQuadrants(const std::string& path) {
  std::ofstream(path, std::ios::binary) << testing::Png(2, 2, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255});
}

void ExpectColour(const glm::dvec4& got, const Vec3& want, const std::string& what, double tolerance = 1e-4) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << what << " channel " << c;
}

std::string LoadError(const std::string& path, const std::string& sceneChoice = "") {
  try {
    LoadGltfScene(path, sceneChoice);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GltfFeatures, ARequiredExtensionNotReadStopsTheLoadNamingItAndTheFix) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  Json j = QuadPerMaterial(b, Json::array({Json::object()}));
  for (const auto& [ext, fix] : {std::pair{"KHR_texture_basisu", "gltf-transform ktxdecompress"}, {"EXT_texture_webp", "without it"}}) {
    j["extensionsUsed"] = {ext};
    j["extensionsRequired"] = {ext};
    // An image tinygltf could not decode: the check must come first to give its own message.
    j["images"] = {{{"uri", "texture.ktx2"}}};
    const std::string path = Write(dir / "required.gltf", j), e = LoadError(path);
    EXPECT_NE(e.find("requires the glTF extension " + std::string(ext)), std::string::npos) << e;
    EXPECT_NE(e.find(fix), std::string::npos) << e;
    EXPECT_NE(e.find(path), std::string::npos) << e;
  }
  // A required extension the loader reads is fine.
  j.erase("images");
  j["extensionsUsed"] = {"KHR_texture_transform"};
  j["extensionsRequired"] = {"KHR_texture_transform"};
  EXPECT_TRUE(LoadGltfScene(Write(dir / "fine.gltf", j)).warnings.empty());
}

TEST(GltfFeatures, ExtensionsUsedButIgnoredAreListedInOneWarning) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  Json j = QuadPerMaterial(b, Json::array({Json::object()}));
  j["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_texture_transform", "KHR_materials_sheen"};
  const LoadedScene s = LoadGltfScene(Write(dir / "used.gltf", j));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("ignored"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("KHR_materials_clearcoat, KHR_materials_sheen"), std::string::npos) << s.warnings[0];
  EXPECT_EQ(s.warnings[0].find("KHR_texture_transform"), std::string::npos) << s.warnings[0];
}

TEST(GltfFeatures, TextureLookupsHonourTheUvSetTheTransformAndTheWrapModes) {
  testing::TempDir dir;
  WriteQuadrants(dir / "quadrants.png");
  // Every corner has TEXCOORD_0 (0.25, 0.25), the red texel, and TEXCOORD_1 (0.75, 0.25), green.
  auto textured = [](const Json& info, int texture = 0) {
    Json t = info;
    t["index"] = texture;
    return Json{{"pbrMetallicRoughness", {{"baseColorTexture", t}}}};
  };
  auto transform = [](const Json& t) { return Json{{"extensions", {{"KHR_texture_transform", t}}}}; };
  struct Case {
    const char* what;
    Json material;
    Vec3 want;
  };
  const std::vector<Case> cases = {
      {"TEXCOORD_0", textured(Json::object()), {1, 0, 0}},
      {"texCoord 1", textured({{"texCoord", 1}}), {0, 1, 0}},
      {"offset", textured(transform({{"offset", {0, 0.5}}})), {0, 0, 1}},
      // (0.25, 0.25) turned by π/2 is (0.25, −0.25), repeated to (0.25, 0.75): blue (the other
      // sense of rotation gives green).
      {"rotation", textured(transform({{"rotation", kPi / 2}})), {0, 0, 1}},
      {"scale", textured(transform({{"scale", {3, 3}}})), {1, 1, 1}},
      {"the transform's texCoord", textured(transform({{"texCoord", 1}})), {0, 1, 0}},
      // u 1.25: repeat reads red, clamp-to-edge the last column (green).
      {"clamp-to-edge", textured(transform({{"offset", {1.0, 0}}}), 1), {0, 1, 0}},
      // u 1.75: repeat reads green, mirrored repeat the first column again (red).
      {"mirrored-repeat", textured(transform({{"offset", {1.5, 0}}}), 2), {1, 0, 0}},
      {"emissive texCoord 1", {{"emissiveFactor", {1, 1, 1}}, {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}}}, {0, 1, 0}},
      {"emissive offset",
       {{"emissiveFactor", {1, 1, 1}}, {"emissiveTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.5}}}}}}}}},
       {1, 1, 1}},
  };
  Json materials = Json::array();
  for (const Case& c : cases) materials.push_back(c.material);
  testing::GltfBuffer b;
  Json j = QuadPerMaterial(b, materials);
  j["images"] = {{{"uri", "quadrants.png"}}};
  j["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33071}}, {{"wrapS", 33648}, {"wrapT", 33648}}};
  j["textures"] = {{{"source", 0}}, {{"source", 0}, {"sampler", 0}}, {{"source", 0}, {"sampler", 1}}};
  j["extensionsUsed"] = {"KHR_texture_transform"};
  const LoadedScene s = LoadGltfScene(Write(dir / "lookups.gltf", j));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  for (size_t k = 0; k < cases.size(); ++k) {
    const bool emissive = std::string(cases[k].what).rfind("emissive", 0) == 0;
    for (uint32_t t : {uint32_t(2 * k), uint32_t(2 * k + 1)})
      for (const Vec2 at : {Vec2{1.0 / 3, 1.0 / 3}, Vec2{0.8, 0.1}})
        ExpectColour(emissive ? glm::dvec4(s.scene.Emission(t, at.x, at.y), 1) : s.scene.BaseColor(t, at.x, at.y), cases[k].want, cases[k].what);
  }
}

TEST(GltfFeatures, VertexColoursMultiplyTheBaseColour) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  const Quad q = AddQuad(b);
  // Float RGB; normalized unsigned byte RGBA; normalized unsigned short RGBA; and none (white).
  const std::vector<float> rgb = {1, 0.5f, 0.25f, 1, 0.5f, 0.25f, 0, 1, 0, 1, 0.5f, 0.25f};
  const std::vector<uint8_t> rgba8 = {255, 0, 51, 255, 255, 0, 51, 255, 255, 0, 51, 255, 255, 0, 51, 255};
  const std::vector<uint16_t> rgba16 = {0, 65535, 0, 32768, 0, 65535, 0, 32768, 0, 65535, 0, 32768, 0, 65535, 0, 32768};
  const int c3 = b.Add(rgb, kFloat, 3), c8 = b.Add(rgba8, kUbyte, 4, true), c16 = b.Add(rgba16, kUshort, 4, true);
  Json prims = Json::array();
  for (const int colour : {c3, c8, c16, -1}) {
    Json attributes = {{"POSITION", q.position}};
    if (colour >= 0) attributes["COLOR_0"] = colour;
    prims.push_back({{"attributes", attributes}, {"indices", q.indices}, {"material", 0}});
  }
  Json j = {{"asset", {{"version", "2.0"}}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", prims}}}},
            {"materials", {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1.0}}}}}}}};
  b.Into(j);
  const LoadedScene s = LoadGltfScene(Write(dir / "colours.gltf", j));
  // Triangle 0 is corners (0, 1, 2): at its corner 2 (u = 0, v = 1) the third vertex colour, green.
  ExpectColour(s.scene.BaseColor(0, 0, 0), {0.8, 0.4, 0.2}, "float RGB at corner 0");
  ExpectColour(s.scene.BaseColor(0, 0, 1), {0, 0.8, 0}, "float RGB at corner 2");
  ExpectColour(s.scene.BaseColor(0, 0, 0.5), {0.4, 0.6, 0.1}, "float RGB halfway");
  ExpectColour(s.scene.BaseColor(2, 0.3, 0.3), {0.8, 0, 0.16}, "normalized byte RGBA");
  ExpectColour(s.scene.BaseColor(4, 0.3, 0.3), {0, 0.8, 0}, "normalized short RGBA");
  EXPECT_NEAR(s.scene.BaseColor(4, 0.3, 0.3).w, 32768.0 / 65535.0, 1e-6) << "COLOR_0's alpha multiplies the base alpha";
  ExpectColour(s.scene.BaseColor(6, 0.3, 0.3), {0.8, 0.8, 0.8}, "no COLOR_0");
  // Integer colours that are not normalized are not colours.
  j["accessors"][c8].erase("normalized");
  const std::string e = LoadError(Write(dir / "raw.gltf", j));
  EXPECT_NE(e.find("COLOR_0 accessor " + std::to_string(c8) + " is not VEC3 or VEC4"), std::string::npos) << e;
}

TEST(GltfFeatures, AnUnlitMaterialEmitsItsBaseColourAndReflectsNothing) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  Json j = QuadPerMaterial(
      b, {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 0.5}}}}, {"extensions", {{"KHR_materials_unlit", Json::object()}}}},
          {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 0.5}}}}}});
  j["extensionsUsed"] = {"KHR_materials_unlit"};
  const LoadedScene s = LoadGltfScene(Write(dir / "unlit.gltf", j));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  const Vec3 e = s.scene.Emission(0, 0.3, 0.3);
  ExpectColour(glm::dvec4(e, 1), {0.2, 0.4, 0.6}, "unlit emission");
  ExpectColour(s.scene.BaseColor(0, 0.3, 0.3), {0, 0, 0}, "unlit reflection");
  EXPECT_EQ(s.scene.BaseColor(0, 0.3, 0.3).w, 0.5) << "its alpha still applies";
  ExpectColour(glm::dvec4(s.scene.Emission(2, 0.3, 0.3), 1), {0, 0, 0}, "lit emission");
  ExpectColour(s.scene.BaseColor(2, 0.3, 0.3), {0.2, 0.4, 0.6}, "lit reflection");
}

TEST(GltfFeatures, StripsAndFansBecomeTrianglesFacingAsWritten) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  // The unit quad (y = 0, seen from +y counter-clockwise) as a strip, and the quad beside it (x + 2)
  // as an indexed fan around its corner.
  const std::vector<float> strip = {0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1};
  const std::vector<float> fan = {2, 0, 0, 2, 0, 1, 3, 0, 1, 3, 0, 0};
  const std::vector<uint8_t> fanOrder = {0, 1, 2, 3};
  const int sp = b.Add(strip, kFloat, 3), fp = b.Add(fan, kFloat, 3), fi = b.Add(fanOrder, kUbyte, 1);
  const Json prims = {{{"attributes", {{"POSITION", sp}}}, {"mode", 5}},
                      {{"attributes", {{"POSITION", fp}}}, {"indices", fi}, {"mode", 6}},
                      {{"attributes", {{"POSITION", sp}}}, {"mode", 1}}};
  Json j = {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}}, {"meshes", {{{"primitives", prims}}}}};
  b.Into(j);
  const LoadedScene s = LoadGltfScene(Write(dir / "strips.gltf", j));
  ASSERT_EQ(s.scene.TriangleCount(), 4u);
  double area = 0;
  for (uint32_t t = 0; t < 4; ++t) {
    const Vec3 n = s.scene.FrontNormal(t);
    EXPECT_NEAR(n.y, 1.0, 1e-12) << "triangle " << t << " faces " << n.x << " " << n.y << " " << n.z;
    const Vec3 &p0 = s.scene.positions[s.scene.indices[3 * t]], &p1 = s.scene.positions[s.scene.indices[3 * t + 1]],
               &p2 = s.scene.positions[s.scene.indices[3 * t + 2]];
    area += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
  }
  EXPECT_NEAR(area, 2.0, 1e-12) << "the two quads, each covered once";
  ASSERT_EQ(s.warnings.size(), 1u);  // the lines are still skipped, and said so
  EXPECT_NE(s.warnings[0].find("mode 1 (points or lines) is skipped"), std::string::npos) << s.warnings[0];
}

TEST(GltfFeatures, SparseAccessorsReplaceTheirElements) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  // Quad corners (0,0,0) (0,0,1) (1,0,1) (1,0,0); the first primitive's base values have corner 2
  // at the origin and the sparse values put it back; the second has no buffer view (zeros) and
  // three sparse corners, the fourth staying at (0, 0, 0).
  const std::vector<float> base = {0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0}, fix = {1, 0, 1}, three = {0, 0, 1, 1, 0, 1, 1, 0, 0};
  const std::vector<uint16_t> at = {2}, at3 = {1, 2, 3}, idx = {0, 1, 2, 0, 2, 3};
  const int p0 = b.Add(base, kFloat, 3), fixAt = b.Add(at, kUshort, 1), fixValues = b.Add(fix, kFloat, 3);
  const int threeAt = b.Add(at3, kUshort, 1), threeValues = b.Add(three, kFloat, 3), ix = b.Add(idx, kUshort, 1);
  Json j = {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}}};
  b.Into(j);
  auto sparse = [&](int count, int indicesAccessor, int valuesAccessor) {
    return Json{{"count", count},
                {"indices", {{"bufferView", j["accessors"][indicesAccessor]["bufferView"]}, {"componentType", kUshort}}},
                {"values", {{"bufferView", j["accessors"][valuesAccessor]["bufferView"]}}}};
  };
  j["accessors"][p0]["sparse"] = sparse(1, fixAt, fixValues);
  j["accessors"].push_back({{"componentType", kFloat}, {"count", 4}, {"type", "VEC3"}, {"sparse", sparse(3, threeAt, threeValues)}});
  const int p1 = int(j["accessors"].size()) - 1;
  Json prims = Json::array();
  for (const int position : {p0, p1}) prims.push_back({{"attributes", {{"POSITION", position}}}, {"indices", ix}});
  j["meshes"] = Json::array({{{"primitives", prims}}});
  const LoadedScene s = LoadGltfScene(Write(dir / "sparse.gltf", j));
  ASSERT_EQ(s.scene.positions.size(), 8u);
  const std::vector<Vec3> want = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};
  for (size_t k = 0; k < 8; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(s.scene.positions[k][c], want[k % 4][c]) << "vertex " << k << " axis " << c;
  // A sparse index past the accessor's elements is refused.
  j["accessors"][p1]["count"] = 3;
  const std::string e = LoadError(Write(dir / "past.gltf", j));
  EXPECT_NE(e.find("sparse index 3 is past its 3 elements"), std::string::npos) << e;
}

TEST(GltfFeatures, SceneChoosesAmongSeveralScenesByIndexOrName) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  const Quad q = AddQuad(b);
  Json j = {{"asset", {{"version", "2.0"}}},
            {"scene", 1},
            {"scenes", {{{"name", "small"}, {"nodes", {0}}}, {{"name", "big"}, {"nodes", {0, 1}}}}},
            {"nodes", {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", q.position}}}, {"indices", q.indices}}}}}}}};
  b.Into(j);
  const std::string path = Write(dir / "scenes.gltf", j);
  EXPECT_EQ(LoadGltfScene(path).scene.PlacedTriangleCount(), 4u) << "the file's default scene, 1";
  EXPECT_EQ(LoadGltfScene(path, "0").scene.PlacedTriangleCount(), 2u);
  EXPECT_EQ(LoadGltfScene(path, "small").scene.PlacedTriangleCount(), 2u);
  EXPECT_EQ(LoadGltfScene(path, "big").scene.PlacedTriangleCount(), 4u);
  try {
    LoadGltfScene(path, "medium");
    ADD_FAILURE() << "no error for an unknown scene";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("no scene 'medium' (its scenes: 0 'small', 1 'big')"), std::string::npos) << e.what();
  }
  j.erase("scene");
  EXPECT_EQ(LoadGltfScene(Write(dir / "first.gltf", j)).scene.PlacedTriangleCount(), 2u) << "no default scene: the first";
}

TEST(GltfFeatures, GpuInstancingPlacesEveryInstanceAfterItsNode) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  const Quad q = AddQuad(b);
  // Three instances of the unit quad: moved 5 along x; turned a quarter turn about z; scaled 2.
  const std::vector<float> translation = {5, 0, 0, 0, 0, 0, 0, 0, 0};
  const float h = float(std::sqrt(0.5));
  const std::vector<float> rotation = {0, 0, 0, 1, 0, 0, h, h, 0, 0, 0, 1};
  const std::vector<float> scale = {1, 1, 1, 1, 1, 1, 2, 2, 2};
  const int t = b.Add(translation, kFloat, 3), r = b.Add(rotation, kFloat, 4), sc = b.Add(scale, kFloat, 3);
  Json j = {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"EXT_mesh_gpu_instancing"}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes",
             {{{"mesh", 0},
               {"translation", {0, 10, 0}},
               {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", t}, {"ROTATION", r}, {"SCALE", sc}}}}}}}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", q.position}}}, {"indices", q.indices}}}}}}}};
  b.Into(j);
  const LoadedScene s = LoadGltfScene(Write(dir / "instanced.gltf", j));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  ASSERT_EQ(s.scene.instances.size(), 3u);
  EXPECT_EQ(s.scene.TriangleCount(), 2u) << "the mesh is stored once";
  EXPECT_EQ(s.scene.PlacedTriangleCount(), 6u);
  // Quad corner (1, 0, 1) through each instance, then the node's translation (0, 10, 0).
  const std::vector<Vec3> want = {{6, 10, 1}, {0, 11, 1}, {2, 10, 2}};
  for (size_t k = 0; k < 3; ++k) {
    const Vec3 got = Vec3(s.scene.instances[k].toWorld * glm::dvec4(1, 0, 1, 1));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[k][c], 1e-6) << "instance " << k << " axis " << c;
  }
  Vec3 lo, hi;
  s.scene.Bounds(lo, hi);
  EXPECT_NEAR(lo.x, -0.0, 1e-6);
  EXPECT_NEAR(hi.x, 6.0, 1e-6);
  EXPECT_NEAR(hi.y, 11.0, 1e-6);
  // A single instance is placed too (in world space), and mismatched counts are refused.
  j["accessors"][t]["count"] = 1;
  const std::string e = LoadError(Write(dir / "mismatch.gltf", j));
  EXPECT_NE(e.find("has 3 elements, the other attributes 1"), std::string::npos) << e;
  j["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {{"TRANSLATION", t}};
  const LoadedScene one = LoadGltfScene(Write(dir / "one.gltf", j));
  EXPECT_TRUE(one.scene.instances.empty());
  Vec3 lo1, hi1;
  one.scene.Bounds(lo1, hi1);
  EXPECT_NEAR(lo1.x, 5.0, 1e-6);
  EXPECT_NEAR(lo1.y, 10.0, 1e-6);
}

TEST(GltfFeatures, QuantizedPositionsAndUvsAreDequantizedByTheirNodes) {
  testing::TempDir dir;
  WriteQuadrants(dir / "quadrants.png");
  testing::GltfBuffer b;
  constexpr int kByte = 5120, kShort = 5122;
  // The unit quad three ways: normalized signed shorts (±32767 is ±1) under a node that scales
  // by 0.5 and moves by 0.5; unnormalized unsigned bytes (0 or 4) under a node scaling by 0.25;
  // unnormalized signed bytes (-1 or 1) with a scale and a shift.
  const std::vector<int16_t> shorts = {-32767, 0, -32767, -32767, 0, 32767, 32767, 0, 32767, 32767, 0, -32767};
  const std::vector<uint8_t> bytes = {0, 0, 0, 0, 0, 4, 4, 0, 4, 4, 0, 0};
  const std::vector<int8_t> signedBytes = {-1, 0, -1, -1, 0, 1, 1, 0, 1, 1, 0, -1};
  // Normalized unsigned byte UVs: 64/255 ≈ 0.25, the red texel; normalized signed byte 95/127 ≈ 0.75, green.
  const std::vector<uint8_t> uv8 = {64, 64, 64, 64, 64, 64, 64, 64};
  const std::vector<int8_t> uvSigned = {95, 32, 95, 32, 95, 32, 95, 32};
  const std::vector<uint16_t> idx = {0, 1, 2, 0, 2, 3};
  const int ps = b.Add(shorts, kShort, 3, true), pb = b.Add(bytes, kUbyte, 3), psb = b.Add(signedBytes, kByte, 3);
  const int t8 = b.Add(uv8, kUbyte, 2, true), ts = b.Add(uvSigned, kByte, 2, true), ix = b.Add(idx, kUshort, 1);
  auto mesh = [&](int position, int uv) {
    return Json{{"primitives", {{{"attributes", {{"POSITION", position}, {"TEXCOORD_0", uv}}}, {"indices", ix}, {"material", 0}}}}};
  };
  Json j = {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"KHR_mesh_quantization"}},
            {"extensionsRequired", {"KHR_mesh_quantization"}},
            {"scenes", {{{"nodes", {0, 1, 2}}}}},
            {"nodes",
             {{{"mesh", 0}, {"translation", {0.5, 0, 0.5}}, {"scale", {0.5, 0.5, 0.5}}},
              {{"mesh", 1}, {"translation", {2, 0, 0}}, {"scale", {0.25, 0.25, 0.25}}},
              {{"mesh", 2}, {"translation", {4.5, 0, 0.5}}, {"scale", {0.5, 0.5, 0.5}}}}},
            {"meshes", {mesh(ps, t8), mesh(pb, ts), mesh(psb, t8)}},
            {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
            {"images", {{{"uri", "quadrants.png"}}}},
            {"textures", {{{"source", 0}}}}};
  b.Into(j);
  const LoadedScene s = LoadGltfScene(Write(dir / "quantized.gltf", j));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  ASSERT_EQ(s.scene.positions.size(), 12u);
  const std::vector<Vec3> quad = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};
  for (size_t k = 0; k < 12; ++k) {
    const size_t quadIndex = k / 4;  // a whole number: quads are 2 m apart
    const Vec3 want = quad[k % 4] + Vec3{2.0 * double(quadIndex), 0, 0};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.scene.positions[k][c], want[c], 1e-4) << "vertex " << k << " axis " << c;
  }
  // Within 1% (the UVs are a texel-centre's 0.25 and 0.75 only to 8 bits, and the lookup is bilinear).
  ExpectColour(s.scene.BaseColor(0, 0.3, 0.3), {1, 0, 0}, "normalized unsigned byte UVs", 0.01);
  ExpectColour(s.scene.BaseColor(2, 0.3, 0.3), {0, 1, 0}, "normalized signed byte UVs", 0.01);
}

TEST(GltfFeatures, MorphTargetsTakeTheirDefaultWeights) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  const Quad q = AddQuad(b);
  const std::vector<float> up = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  const int target = b.Add(up, kFloat, 3);
  Json j = {{"asset", {{"version", "2.0"}}},
            {"scenes", {{{"nodes", {0, 1}}}}},
            {"nodes", {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}, {"weights", {2.0}}}}}};
  Json prim = {{"attributes", {{"POSITION", q.position}}}, {"indices", q.indices}};
  prim["targets"] = Json::array({{{"POSITION", target}}});
  j["meshes"] = Json::array({{{"weights", {0.5}}, {"primitives", Json::array({prim})}}});
  b.Into(j);
  const LoadedScene s = LoadGltfScene(Write(dir / "morph.gltf", j));
  EXPECT_TRUE(s.scene.instances.empty()) << "each placement has its own shape";
  ASSERT_EQ(s.scene.positions.size(), 8u);
  for (size_t k = 0; k < 8; ++k)
    EXPECT_NEAR(s.scene.positions[k].y, k < 4 ? 0.5 : 2.0, 1e-9) << "vertex " << k << ": the mesh's weight, then the node's";
  EXPECT_NEAR(s.scene.positions[6].x, 6.0, 1e-9);
}

TEST(GltfFeatures, MorphTargetsMoveUvsAndVertexColoursByTheirWeights) {
  testing::TempDir dir;
  WriteQuadrants(dir / "quadrants.png");
  testing::GltfBuffer b;
  const Quad q = AddQuad(b);  // TEXCOORD_0 (0.25, 0.25): red; TEXCOORD_1 (0.75, 0.25): green
  const std::vector<float> white = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  std::vector<float> right, down, tint;  // per corner: UV + (1, 0), UV + (0, 1), colour + (−1, 0, −2)
  for (int k = 0; k < 4; ++k) right.insert(right.end(), {1, 0}), down.insert(down.end(), {0, 1}), tint.insert(tint.end(), {-1, 0, -2});
  const int colour = b.Add(white, kFloat, 4), toRight = b.Add(right, kFloat, 2), toDown = b.Add(down, kFloat, 2), toTint = b.Add(tint, kFloat, 3);
  // At weight 0.5: primitive 0 reads TEXCOORD_0 at (0.75, 0.25), green; primitive 1 reads
  // TEXCOORD_1 at (0.75, 0.75), white, times COLOR_0 (0.5, 1, 0).
  Json p0 = {{"attributes", {{"POSITION", q.position}, {"TEXCOORD_0", q.uv0}}}, {"indices", q.indices}, {"material", 0}};
  p0["targets"] = Json::array({{{"TEXCOORD_0", toRight}}});
  Json p1 = {{"attributes", {{"POSITION", q.position}, {"TEXCOORD_1", q.uv1}, {"COLOR_0", colour}}}, {"indices", q.indices}, {"material", 1}};
  p1["targets"] = Json::array({{{"TEXCOORD_1", toDown}, {"COLOR_0", toTint}}});
  Json j = {{"asset", {{"version", "2.0"}}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"weights", {0.5}}, {"primitives", {p0, p1}}}}},
            {"materials",
             {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
              {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}}}}}},
            {"images", {{{"uri", "quadrants.png"}}}},
            {"textures", {{{"source", 0}}}}};
  b.Into(j);
  const LoadedScene s = LoadGltfScene(Write(dir / "morph_uv.gltf", j));
  ExpectColour(s.scene.BaseColor(0, 0.3, 0.3), {0, 1, 0}, "TEXCOORD_0 moved by its target");
  ExpectColour(s.scene.BaseColor(2, 0.3, 0.3), {0.5, 1, 0}, "TEXCOORD_1 and COLOR_0 moved by theirs");
  // At weight 0 the base attributes are read.
  j["meshes"][0]["weights"] = {0.0};
  const LoadedScene base = LoadGltfScene(Write(dir / "base.gltf", j));
  ExpectColour(base.scene.BaseColor(0, 0.3, 0.3), {1, 0, 0}, "TEXCOORD_0");
  ExpectColour(base.scene.BaseColor(2, 0.3, 0.3), {0, 1, 0}, "TEXCOORD_1, white COLOR_0");
  // A target that does not match the primitive is refused, naming it.
  j["meshes"][0]["weights"] = {1.0};
  j["meshes"][0]["primitives"][1]["targets"][0]["COLOR_0"] = toRight;
  const std::string e = LoadError(Write(dir / "bad.gltf", j));
  EXPECT_NE(e.find("morph target 0 COLOR_0 does not match POSITION (or is not VEC3 or VEC4)"), std::string::npos) << e;
}

TEST(GltfFeatures, SkinnedMeshesArePosedByTheirJoints) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  const Quad q = AddQuad(b);
  // Corners 0, 1 follow joint 0; corner 2 joint 1; corner 3 half of each.
  const std::vector<uint8_t> joints = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
  const std::vector<float> weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0};
  // Joint 1's inverse bind matrix undoes a bind pose 1 up: posed 3 up, it moves its vertices 2 up.
  const std::vector<float> inverseBind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
  const int jo = b.Add(joints, kUbyte, 4), we = b.Add(weights, kFloat, 4), ib = b.Add(inverseBind, kFloat, 4);
  Json j = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0, 1}}}}},
      // The skinned node's own transform is ignored (glTF: joints alone place it).
      {"nodes",
       {{{"mesh", 0}, {"skin", 0}, {"translation", {100, 0, 0}}}, {{"translation", {0, 0, 0}}, {"children", {2}}}, {{"translation", {0, 3, 0}}}}},
      {"skins", {{{"joints", {1, 2}}, {"inverseBindMatrices", ib}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", q.position}, {"JOINTS_0", jo}, {"WEIGHTS_0", we}}}, {"indices", q.indices}}}}}}}};
  b.Into(j);
  j["accessors"][ib]["type"] = "MAT4";
  j["accessors"][ib]["count"] = 2;
  const LoadedScene s = LoadGltfScene(Write(dir / "skin.gltf", j));
  ASSERT_EQ(s.scene.positions.size(), 4u);
  const std::vector<Vec3> want = {{0, 0, 0}, {0, 0, 1}, {1, 2, 1}, {1, 1, 0}};
  for (size_t k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.scene.positions[k][c], want[k][c], 1e-9) << "vertex " << k << " axis " << c;
  // A vertex naming a joint the skin does not have is refused.
  j["skins"][0]["joints"] = {1};
  j["accessors"][ib]["count"] = 1;
  const std::string e = LoadError(Write(dir / "joint.gltf", j));
  EXPECT_NE(e.find("vertex 2 names joint 1 of a skin of 1"), std::string::npos) << e;
}

TEST(GltfFeatures, SpecularGlossinessDiffuseIsTheBaseColourAndTransmissionPassesAsAlpha) {
  testing::TempDir dir;
  WriteQuadrants(dir / "quadrants.png");
  testing::GltfBuffer b;
  const Json specGloss = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.1, 0.1, 0.1, 1}}}},
                          {"extensions", {{"KHR_materials_pbrSpecularGlossiness", {{"diffuseFactor", {0.5, 0.25, 1.0, 0.8}}}}}}};
  const Json specGlossTextured = {{"extensions", {{"KHR_materials_pbrSpecularGlossiness", {{"diffuseTexture", {{"index", 0}, {"texCoord", 1}}}}}}}};
  const Json glass = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.9, 0.9, 1}}}},
                      {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 0.75}}}}}};
  Json j = QuadPerMaterial(b, {specGloss, specGlossTextured, glass});
  j["images"] = {{{"uri", "quadrants.png"}}};
  j["textures"] = {{{"source", 0}}};
  j["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness", "KHR_materials_transmission"};
  const LoadedScene s = LoadGltfScene(Write(dir / "materials.gltf", j));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  ExpectColour(s.scene.BaseColor(0, 0.3, 0.3), {0.5, 0.25, 1.0}, "diffuseFactor");
  EXPECT_NEAR(s.scene.BaseColor(0, 0.3, 0.3).w, 0.8, 1e-9);
  ExpectColour(s.scene.BaseColor(2, 0.3, 0.3), {0, 1, 0}, "diffuseTexture on TEXCOORD_1");
  const Material& m = s.scene.materials[2];
  EXPECT_EQ(m.alphaMode, AlphaMode::Blend) << "transmission passes light as alpha does";
  EXPECT_NEAR(s.scene.BaseColor(4, 0.3, 0.3).w, 0.25, 1e-9);
}

TEST(GltfFeatures, TransmissionTextureScalesTheTransmissionFactorAndVolumeIsListedAsIgnored) {
  testing::TempDir dir;
  WriteQuadrants(dir / "quadrants.png");
  // R = 128: linear data, 0.502 (as sRGB colour it would decode to 0.216).
  std::ofstream(dir / "grey.png", std::ios::binary) << testing::Png(1, 1, {128, 0, 0});
  testing::GltfBuffer b;
  auto glass = [](int texture, int texCoord) {
    return Json{
        {"extensions",
         {{"KHR_materials_transmission", {{"transmissionFactor", 0.8}, {"transmissionTexture", {{"index", texture}, {"texCoord", texCoord}}}}},
          {"KHR_materials_volume", {{"thicknessFactor", 0.1}}}}}};
  };
  // Quad UVs: set 0 at the red quadrant (R 1), set 1 at the green one (R 0).
  Json j = QuadPerMaterial(b, {glass(0, 0), glass(0, 1), glass(1, 0)});
  j["images"] = {{{"uri", "quadrants.png"}}, {{"uri", "grey.png"}}};
  j["textures"] = {{{"source", 0}}, {{"source", 1}}};
  j["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_volume"};
  const LoadedScene s = LoadGltfScene(Write(dir / "glass.gltf", j));
  EXPECT_NEAR(s.scene.BaseColor(0, 0.3, 0.3).w, 1 - 0.8, 1e-6) << "R 1: the whole factor";
  EXPECT_NEAR(s.scene.BaseColor(2, 0.3, 0.3).w, 1.0, 1e-6) << "R 0: opaque";
  EXPECT_NEAR(s.scene.BaseColor(4, 0.3, 0.3).w, 1 - 0.8 * 128 / 255.0, 1e-6) << "R read as linear data";
  for (const Material& m : s.scene.materials) EXPECT_TRUE(m.name == "(default)" || m.alphaMode == AlphaMode::Blend) << m.name;
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("glTF extensions ignored (the bake does not read them): KHR_materials_volume"), std::string::npos) << s.warnings[0];
  ASSERT_EQ(s.extensions.size(), 2u);
  EXPECT_EQ(s.extensions[0].treatment, "approximated");
  EXPECT_EQ(s.extensions[1].name, "KHR_materials_volume");
  EXPECT_EQ(s.extensions[1].treatment, "ignored");
}

TEST(GltfFeatures, OnlyTheImagesTheBakeReadsAreDecodedAndEightBitOnesStayBytes) {
  testing::TempDir dir;
  WriteQuadrants(dir / "quadrants.png");
  // A normal map whose PNG header is right but whose data is not: never decoded, so no error.
  std::string png;
  {
    std::ifstream in(dir / "quadrants.png", std::ios::binary);
    png.assign((std::istreambuf_iterator<char>(in)), {});
  }
  png.resize(40);
  std::ofstream(dir / "normal.png", std::ios::binary) << png;
  testing::GltfBuffer b;
  Json j = QuadPerMaterial(b, {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}, {"normalTexture", {{"index", 1}}}}});
  j["images"] = {{{"uri", "quadrants.png"}}, {{"uri", "normal.png"}}};
  j["textures"] = {{{"source", 0}}, {{"source", 1}}};
  const LoadedScene s = LoadGltfScene(Write(dir / "images.gltf", j));
  ASSERT_EQ(s.scene.textures.size(), 1u);
  const MaterialTexture& t = s.scene.textures[0];
  EXPECT_TRUE(t.rgba.empty());
  EXPECT_EQ(t.srgb8.size(), 16u) << "2x2 RGBA bytes";
  EXPECT_EQ(t.Bytes(), 16u);
  ExpectColour(s.scene.BaseColor(0, 0.3, 0.3), {1, 0, 0}, "read through the sRGB table");
  // The same broken image as the base colour is refused, naming it.
  j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 1;
  const std::string e = LoadError(Write(dir / "broken.gltf", j));
  EXPECT_NE(e.find("image 1 ('normal.png') could not be decoded"), std::string::npos) << e;
}

TEST(GltfFeatures, ExcludeLeavesNodesAndMeshesOutAndDoubleSidedTurnsEverySurface) {
  testing::TempDir dir;
  testing::GltfBuffer b;
  const Quad q = AddQuad(b);
  // Node "sky" (with its child "cloud") and node "floor" place mesh "quad"; node "wall" places "panel".
  const Json prim = {{"attributes", {{"POSITION", q.position}}}, {"indices", q.indices}};
  Json j = {{"asset", {{"version", "2.0"}}},
            {"scenes", {{{"nodes", {0, 2, 3}}}}},
            {"nodes",
             {{{"name", "sky"}, {"mesh", 0}, {"children", {1}}},
              {{"name", "cloud"}, {"mesh", 0}, {"translation", {0, 5, 0}}},
              {{"name", "floor"}, {"mesh", 0}, {"translation", {0, -1, 0}}},
              {{"name", "wall"}, {"mesh", 1}}}},
            {"meshes", {{{"name", "quad"}, {"primitives", {prim}}}, {{"name", "panel"}, {"primitives", {prim}}}}},
            {"materials", {Json::object()}}};
  b.Into(j);
  const std::string path = Write(dir / "edits.gltf", j);
  EXPECT_EQ(LoadGltfScene(path).scene.PlacedTriangleCount(), 8u);
  const LoadedScene sky = LoadGltfScene(path, "", {{"sky"}, false});
  EXPECT_EQ(sky.scene.PlacedTriangleCount(), 4u) << "sky and its child cloud are left out";
  EXPECT_TRUE(sky.warnings.empty()) << sky.warnings[0];
  EXPECT_EQ(LoadGltfScene(path, "", {{"quad"}, false}).scene.PlacedTriangleCount(), 2u) << "every placement of mesh quad";
  const LoadedScene unknown = LoadGltfScene(path, "", {{"panel", "ceiling"}, false});
  EXPECT_EQ(unknown.scene.PlacedTriangleCount(), 6u);
  ASSERT_EQ(unknown.warnings.size(), 1u);
  EXPECT_NE(unknown.warnings[0].find("exclude: no node or mesh of the scene is named 'ceiling'"), std::string::npos) << unknown.warnings[0];
  EXPECT_FALSE(LoadGltfScene(path).scene.materials[0].doubleSided);
  for (const Material& m : LoadGltfScene(path, "", {{}, true}).scene.materials) EXPECT_TRUE(m.doubleSided) << m.name;
}

}  // namespace
}  // namespace probebake
