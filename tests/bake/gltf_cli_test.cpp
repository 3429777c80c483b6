// The glTF side of the command line (issue 12). `probebake info SCENE.gltf`: what a user needs
// before a bake: bounds, triangles, meshes and their placements, lights, materials, textures, the
// extensions used and how each is treated, and a --grid to start from; the probes' "outside the
// bounds" warning gives them; --exclude / `exclude` and --double-sided / `double_sided`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "bake/gltf_writer.h"
#include "bake/scene_builders.h"
#include "cli/shard_runs.h"
#include "test_support.h"

namespace probebake {
namespace {

using testing::Quote;
using testing::RunProbebake;

// A closed box from (-1, -1, -1) to (1, 2, 3) with a point light, placed once, plus the same box
// file's extensionsUsed naming one extension approximated and one ignored.
std::string BoxScene(const testing::TempDir& dir) {
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 2, 3}, testing::AddMaterial(s, {0.5, 0.5, 0.5}, {0, 0, 0}), true);
  Light l;
  l.name = "lamp";
  l.position = {0, 1, 0};
  s.lights.push_back(l);
  nlohmann::json j = nlohmann::json::parse(testing::GltfText(s));
  j["extensionsUsed"].push_back("KHR_materials_unlit");
  j["extensionsUsed"].push_back("KHR_materials_sheen");
  std::string path = dir / "box.gltf";
  std::ofstream(path) << j.dump();
  return path;
}

TEST(GltfCli, DescribesTheSceneAndSuggestsAGrid) {
  testing::TempDir dir;
  const std::string scene = BoxScene(dir);
  const auto r = RunProbebake("info " + Quote(scene) + " --json -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bounds"]["min"], nlohmann::json({-1.0, -1.0, -1.0}));
  EXPECT_EQ(j["bounds"]["max"], nlohmann::json({1.0, 2.0, 3.0}));
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["lights"]["point"], 1);
  EXPECT_EQ(j["materials"], 1);
  EXPECT_EQ(j["textures"]["count"], 0);
  EXPECT_EQ(j["extensions"]["KHR_lights_punctual"], "supported");
  EXPECT_EQ(j["extensions"]["KHR_materials_unlit"], "approximated");
  EXPECT_EQ(j["extensions"]["KHR_materials_sheen"], "ignored");
  // Longest side 4 m: cells of 0.5 m, 5, 7 and 9 probes; and --grid takes it as it is.
  EXPECT_EQ(j["suggested_grid"], "-1,-1,-1:1,2,3:5,7,9");
  const auto bake =
      RunProbebake("probes " + Quote(scene) + " --grid " + j["suggested_grid"].get<std::string>() + " --rays 4 -q -o " + Quote(dir / "p.json"));
  EXPECT_EQ(bake.exitCode, 0) << bake.err;
  const auto text = RunProbebake("info " + Quote(scene));
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("bounds:      (-1, -1, -1) to (1, 2, 3)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("KHR_materials_sheen: ignored"), std::string::npos) << text.out;
  EXPECT_NE(text.err.find("KHR_materials_sheen"), std::string::npos) << "the loader's warning: " << text.err;
}

TEST(GltfCli, TheTexturesTheBakeReadsAndTheirMemoryAreReported) {
  testing::TempDir dir;
  // The box's material reads a 2×2 base-colour PNG (16 bytes as 8-bit RGBA) and names a normal
  // map whose header is right and whose data is cut off: never decoded, not counted.
  nlohmann::json j = nlohmann::json::parse(std::ifstream(BoxScene(dir)));
  const std::string png = testing::Png(2, 2, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255});
  std::ofstream(dir / "colour.png", std::ios::binary) << png;
  std::ofstream(dir / "normal.png", std::ios::binary) << png.substr(0, 40);
  j["images"] = {{{"uri", "colour.png"}}, {{"uri", "normal.png"}}};
  j["textures"] = {{{"source", 0}}, {{"source", 1}}};
  j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  j["materials"][0]["normalTexture"] = {{"index", 1}};
  const std::string scene = dir / "textured.gltf";
  std::ofstream(scene) << j.dump();
  const auto info = RunProbebake("info " + Quote(scene) + " --json -q");
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const nlohmann::json described = nlohmann::json::parse(info.out);
  EXPECT_EQ(described["textures"]["count"], 1);
  EXPECT_EQ(described["textures"]["bytes"], 16);
  const auto bake = RunProbebake("probes " + Quote(scene) + " --points 0,0.5,1 --rays 4 -v -o " + Quote(dir / "p.json"));
  ASSERT_EQ(bake.exitCode, 0) << bake.err;
  EXPECT_NE(bake.err.find(", 1 textures (1 KiB);"), std::string::npos) << bake.err;
}

TEST(GltfCli, ProbesOutsideTheSceneAreWarnedWithItsBounds) {
  testing::TempDir dir;
  const auto r = RunProbebake("probes " + Quote(BoxScene(dir)) + " --points 50,0,0 --rays 4 -o " + Quote(dir / "p.json"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("lies outside the bounds of every surface of"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(-1, -1, -1) to (1, 2, 3)"), std::string::npos) << r.err;
}

TEST(GltfCli, ExcludeAndDoubleSidedFromFlagsAndDescription) {
  testing::TempDir dir;
  // An inward box (the probe inside sees only front faces, lit by its emission) named "shell".
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(s, {0.5, 0.5, 0.5}, {1, 1, 1}), false);
  s.materials[0].name = "shell";
  const std::string scene = dir / "shell.gltf";
  testing::WriteGltf(scene, s);  // one node and one mesh per material, named after it
  auto l0 = [&](const std::string& extra) {
    const std::string out = dir / "p.json";
    const auto r = RunProbebake("probes " + Quote(scene) + " --points 0,0,0 --rays 64 --bounces 0 -o " + Quote(out) + " " + extra);
    EXPECT_EQ(r.exitCode, 0) << extra << "\n" << r.err;
    std::ifstream in(dir / "p.bin", std::ios::binary);
    float c = 0;
    in.read(reinterpret_cast<char*>(&c), 4);
    return std::pair{double(c), r.err};
  };
  // The box faces outward: from inside the probe sees back faces, which absorb: black.
  EXPECT_LT(l0("-q").first, 0.1);
  // Double-sided, its emission reaches the probe: L0 = 2√π · 1 (the red channel's first coefficient).
  EXPECT_NEAR(l0("-q --double-sided").first, 2 * std::sqrt(kPi), 1e-3);
  // Excluded, nothing is left: the load says so, naming no triangles.
  const std::string out = dir / "p.json";
  const auto none = RunProbebake("probes " + Quote(scene) + " --points 0,0,0 --exclude shell -o " + Quote(out));
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_NE(none.err.find("the scene has no triangles"), std::string::npos) << none.err;
  // A name that matches nothing is warned about; an empty one is a usage error.
  const auto [c, err] = l0("--exclude nothing --double-sided");
  EXPECT_NEAR(c, 2 * std::sqrt(kPi), 1e-3);
  EXPECT_NE(err.find("exclude: no node or mesh of the scene is named 'nothing'"), std::string::npos) << err;
  const auto empty = RunProbebake("probes " + Quote(scene) + " --points 0,0,0 --exclude shell,,x -o " + Quote(out));
  EXPECT_EQ(empty.exitCode, 2) << empty.err;
  // The same from a bake description, and its wrong types refused.
  std::ofstream(dir / "bake.json") << R"({"double_sided": true, "exclude": ["nothing"]})";
  EXPECT_NEAR(l0("-q --bake " + Quote(dir / "bake.json")).first, 2 * std::sqrt(kPi), 1e-3);
  std::ofstream(dir / "bad.json") << R"({"exclude": "shell"})";
  const auto bad = RunProbebake("probes " + Quote(scene) + " --points 0,0,0 --bake " + Quote(dir / "bad.json") + " -o " + Quote(out));
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("exclude"), std::string::npos) << bad.err;
}

// A city of one building under a single-sided sky box facing outward ("Sky": seen from inside,
// back faces everywhere), and a closed crate ("Crate") with a probe inside it; or, without the
// sky, the same building and crate under the open sky.
std::string CityScene(const testing::TempDir& dir, bool sky) {
  Scene s;
  testing::AddBox(s, {-2, 0, -2}, {2, 6, 2}, testing::AddMaterial(s, {0.5, 0.5, 0.5}), false);
  s.materials.back().name = "Building";
  testing::AddBox(s, {8, 0, 8}, {9, 1, 9}, testing::AddMaterial(s, {0.5, 0.5, 0.5}), false);
  s.materials.back().name = "Crate";
  if (sky) {
    testing::AddBox(s, {-50, -1, -50}, {50, 50, 50}, testing::AddMaterial(s, {0.8, 0.8, 1.0}), false);
    s.materials.back().name = "Sky";
  }
  std::string path = dir / (sky ? "city.gltf" : "open.gltf");
  testing::WriteGltf(path, s);
  return path;
}

// Four probes in the streets and one inside the crate.
constexpr const char* kCityProbes = " --points \"5,1,0;-5,1,0;0,1,5;0,1,-5;8.5,0.5,8.5\" --rays 64 --sky-color 1,1,1";

TEST(GltfCli, TheMeshThatPutsProbesInsideGeometryIsNamedWithItsFix) {
  testing::TempDir dir;
  const std::string city = CityScene(dir, true);
  const auto r = RunProbebake("probes " + Quote(city) + kCityProbes + " --json -o " + Quote(dir / "p.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("5 of 5 probes are inside geometry"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4 of the 5 probes inside geometry have most (over half) of their back-face hits on mesh 'Sky' (2), placed by "
                       "node 'Sky' (2)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--exclude Sky (the description's \"exclude\"), or make every surface double-sided with --double-sided"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("1 of the 5 probes inside geometry have most (over half) of their back-face hits on mesh 'Crate' (1)"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("mesh 'Building'"), std::string::npos) << "the building's back faces are seen by no probe: " << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["inside_geometry"].size(), 2u) << j.dump();
  EXPECT_EQ(j["inside_geometry"][0]["node"], "Sky");
  EXPECT_EQ(j["inside_geometry"][0]["probes"], 4);
  EXPECT_EQ(j["inside_geometry"][1]["mesh"], "Crate");
  EXPECT_EQ(j["inside_geometry"][1]["node_index"], 1);

  // The fix it names: the sky is left out, and only the crate's probe is still inside.
  const auto fixed = RunProbebake("probes " + Quote(city) + kCityProbes + " --exclude Sky -o " + Quote(dir / "q.json"));
  ASSERT_EQ(fixed.exitCode, 0) << fixed.err;
  EXPECT_NE(fixed.err.find("1 of 5 probes are inside geometry"), std::string::npos) << fixed.err;
  EXPECT_EQ(fixed.err.find("'Sky'"), std::string::npos) << fixed.err;

  // Split over shards, merge names the same meshes, from the parts alone.
  const auto parts = testing::RunShards("probes " + Quote(city) + kCityProbes, 2, dir, "city");
  const auto merged = RunProbebake("merge" + testing::JoinedPaths(parts) + " -o " + Quote(dir / "m.json"));
  ASSERT_EQ(merged.exitCode, 0) << merged.err;
  EXPECT_NE(merged.err.find("probebake merge: warning: 4 of the 5 probes inside geometry have most (over half) of their back-face hits on "
                            "mesh 'Sky' (2), placed by node 'Sky' (2)"),
            std::string::npos)
      << merged.err;
  EXPECT_NE(merged.err.find("1 of the 5 probes inside geometry"), std::string::npos) << merged.err;
}

TEST(GltfCli, NoMeshIsNamedWhenNoProbeIsInsideGeometry) {
  testing::TempDir dir;
  const auto r = RunProbebake("probes " + Quote(CityScene(dir, false)) + " --points \"5,1,0;-5,1,0\" --rays 64 --sky-color 1,1,1 --json -o " +
                              Quote(dir / "p.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("inside geometry"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("back-face hits"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["inside_geometry"].size(), 0u);
}

}  // namespace
}  // namespace probebake
