// Real assets (issue 12): small Khronos sample models (tests/data/gltf, with their licences), each
// paired with an expectation that fails when its feature is dropped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "probebake/formats/gltf_scene.h"
#include "test_support.h"

namespace probebake {
namespace {

std::string Model(const std::string& relative) { return testing::SourcePath("tests/data/gltf/" + relative); }

void ExpectSameBounds(const Scene& a, const Scene& b, double tolerance, const std::string& what) {
  Vec3 alo, ahi, blo, bhi;
  a.Bounds(alo, ahi);
  b.Bounds(blo, bhi);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(alo[c], blo[c], tolerance) << what << " min axis " << c;
    EXPECT_NEAR(ahi[c], bhi[c], tolerance) << what << " max axis " << c;
  }
}

TEST(GltfSampleModels, DracoBoxIsTheBox) {
  const LoadedScene plain = LoadGltfScene(Model("Box/glTF/Box.gltf")), draco = LoadGltfScene(Model("Box/glTF-Draco/Box.gltf"));
  EXPECT_EQ(plain.scene.PlacedTriangleCount(), 12u);
  EXPECT_EQ(draco.scene.PlacedTriangleCount(), 12u);
  ExpectSameBounds(plain.scene, draco.scene, 1e-3, "Box");
  EXPECT_EQ(draco.extensions.at(0).name, "KHR_draco_mesh_compression");
  EXPECT_EQ(draco.extensions.at(0).treatment, "supported");
}

TEST(GltfSampleModels, SimpleInstancingPlaces125Instances) {
  const LoadedScene s = LoadGltfScene(Model("SimpleInstancing/glTF/SimpleInstancing.gltf"));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  ASSERT_EQ(s.scene.instances.size(), 125u);
  EXPECT_EQ(s.scene.PlacedTriangleCount(), 125 * s.scene.TriangleCount());
  // A 5 × 5 × 5 lattice around the origin: its bounds reach out along every axis alike.
  Vec3 lo, hi;
  s.scene.Bounds(lo, hi);
  for (int c = 0; c < 3; ++c) EXPECT_GT(hi[c] - lo[c], 10.0) << "axis " << c;
}

TEST(GltfSampleModels, QuantizedMorphCubeMatchesTheFloatOneAtAnyWeights) {
  const std::string plainPath = Model("AnimatedMorphCube/glTF/AnimatedMorphCube.gltf");
  const std::string quantizedPath = Model("AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf");
  ExpectSameBounds(LoadGltfScene(plainPath).scene, LoadGltfScene(quantizedPath).scene, 1e-3, "default weights");
  // Both files with their morph targets fully on (the file's weights are 0, 0): still the same
  // shape as each other, and not the shape at rest.
  testing::TempDir dir;
  auto weighted = [&](const std::string& path, const std::string& folder) {
    std::ifstream in(path);
    nlohmann::json j = nlohmann::json::parse(in);
    j["meshes"][0]["weights"] = {1.0, 1.0};
    const std::filesystem::path to = dir.Path() / folder;
    std::filesystem::create_directories(to);
    for (const auto& b : j["buffers"]) {
      const std::string uri = b["uri"].get<std::string>();
      std::filesystem::copy_file(std::filesystem::path(path).parent_path() / uri, to / uri);
    }
    const std::string out = (to / "cube.gltf").string();
    std::ofstream(out) << j.dump();
    return LoadGltfScene(out).scene;
  };
  const Scene plain = weighted(plainPath, "plain"), quantized = weighted(quantizedPath, "quantized");
  ExpectSameBounds(plain, quantized, 2e-3, "weights 1, 1");
  Vec3 rlo, rhi, wlo, whi;
  LoadGltfScene(plainPath).scene.Bounds(rlo, rhi);
  plain.Bounds(wlo, whi);
  EXPECT_GT(glm::length(whi - rhi) + glm::length(wlo - rlo), 1e-2) << "the targets move the cube";
}

}  // namespace
}  // namespace probebake
