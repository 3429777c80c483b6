// examples/room.gltf is what ExampleRoom() builds; PROBEBAKE_WRITE_EXAMPLE=1 rewrites it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "example_room.h"
#include "probebake/formats/gltf_scene.h"
#include "gltf_writer.h"
#include "test_support.h"

namespace probebake {
namespace {

TEST(ExampleRoom, FileIsUpToDateAndLoads) {
  const std::string path = testing::SourcePath("examples/room.gltf");
  const std::string want = testing::GltfText(testing::ExampleRoom());
  if (std::getenv("PROBEBAKE_WRITE_EXAMPLE")) testing::WriteGltf(path, testing::ExampleRoom());
  std::ifstream in(path);
  const std::string have((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(have, want) << "examples/room.gltf is stale: rerun this test with PROBEBAKE_WRITE_EXAMPLE=1";
  const LoadedScene s = LoadGltfScene(path);
  EXPECT_EQ(s.scene.TriangleCount(), testing::ExampleRoom().TriangleCount());
  EXPECT_EQ(s.scene.lights.size(), 1u);
}

}  // namespace
}  // namespace probebake
