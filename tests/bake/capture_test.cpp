// Reflection-probe captures of analytic scenes.
#include <gtest/gtest.h>

#include "probebake/transport/capture.h"
#include "scene_builders.h"

namespace probebake {
namespace {

TEST(Capture, SkyOverABlackFloorIsTheSkyAboveAndBlackBelow) {
  // Every ray above the horizon sees the sky Ls, every ray below the black floor: texels wholly
  // above are Ls, wholly below 0, exactly.
  Scene s;
  testing::AddQuad(s, {-1e4, 0, 1e4}, {1e4, 0, 1e4}, {1e4, 0, -1e4}, {-1e4, 0, -1e4}, testing::AddMaterial(s, {0, 0, 0}));
  const RayTracer tracer(s);
  const Environment sky(Vec3{1.5, 1.0, 0.5}, {0, 0, 0});
  BakeWorld w;
  w.tracer = &tracer;
  w.environment = &sky;
  const EnvMap cube = CaptureCube(w, {0, 1, 0}, 16, 4, 1);
  const Image& top = cube.faces[2];     // +Y
  const Image& bottom = cube.faces[3];  // −Y
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      EXPECT_FLOAT_EQ(top.Texel(i, j)[0], 1.5f);
      EXPECT_FLOAT_EQ(top.Texel(i, j)[2], 0.5f);
      EXPECT_FLOAT_EQ(bottom.Texel(i, j)[1], 0.0f);
    }
}

TEST(Capture, FurnaceIsUniform) {
  // Closed box, emission Le, albedo ρ, one bounce: Le (1 + ρ) in every texel, up to the noise of
  // 64 rays per texel mixing emitter and bounce sampling.
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(s, {0.5, 0.5, 0.5}, {2, 2, 2}), true);
  const RayTracer tracer(s);
  const Environment black;
  BakeWorld w;
  w.tracer = &tracer;
  w.environment = &black;
  w.bounces = 1;
  const EnvMap cube = CaptureCube(w, {0.2, 0, -0.1}, 8, 64, 3);
  double sum = 0;
  for (const Image& f : cube.faces)
    for (size_t t = 0; t < f.TexelCount(); ++t) {
      EXPECT_NEAR(f.Data()[4 * t], 3.0, 0.3);
      sum += f.Data()[4 * t];
    }
  EXPECT_NEAR(sum / (6 * 64), 3.0, 0.02);
}

}  // namespace
}  // namespace probebake
