// The environment's importance sampling: each draw's pdf is what Pdf() says of its direction,
// and radiance / pdf averages to the map's integral (an unbiased estimator).
#include <gtest/gtest.h>

#include "probebake/transport/environment.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/resample/resample.h"
#include "test_support.h"

namespace probebake {
namespace {

TEST(Environment, DrawsMatchTheirPdfAndIntegrateTheMap) {
  const EnvMap map = testing::ReadSanitizedMap(testing::SourcePath("examples/courtyard.exr"));
  const ChannelIntegral exact = IntegrateSphere(map);
  for (const double yaw : {0.0, 73.0}) {
    const Environment env(map, 2.0, yaw, {0.1, 0.1, 0.1});
    Rng rng(9);
    for (int k = 0; k < 2000; ++k) {
      const auto s = env.Draw(rng.Uniform(), rng);
      ASSERT_TRUE(s) << k;
      EXPECT_NEAR(env.Pdf(s->direction), s->pdf, 1e-5 * s->pdf) << k;
    }
    const int n = 400000;
    double sum[3] = {0, 0, 0};
    int misses = 0;
    for (int k = 0; k < n; ++k) {
      const auto s = env.Draw(rng.Uniform(), rng);
      if (!s) {
        ++misses;
        continue;
      }
      const Vec3 l = env.Radiance(s->direction);
      for (int c = 0; c < 3; ++c) sum[c] += l[c] / s->pdf / n;
    }
    EXPECT_EQ(misses, 0);
    for (int c = 0; c < 3; ++c) {
      const double want = 2.0 * exact.rgb[c] + kFourPi * 0.1;
      EXPECT_NEAR(sum[c], want, 0.01 * want) << "yaw " << yaw << " channel " << c;
    }
  }
}

TEST(Environment, ConstantColourIsUniform) {
  const Environment env(Vec3{1, 2, 3}, {0.5, 0.5, 0.5});
  Rng rng(1);
  const auto s = env.Draw(rng.Uniform(), rng);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->pdf, 1 / kFourPi);
  EXPECT_DOUBLE_EQ(env.Radiance(s->direction).z, 3.5);
  EXPECT_TRUE(Environment().IsBlack());
}

}  // namespace
}  // namespace probebake

namespace probebake {
namespace {

TEST(Environment, OneTexelSunIsDrawnAtTheMapsResolution) {
  // The 30,000-nit one-texel sun over the courtyard: next-event estimation draws it from the
  // peaks' table at the map's own resolution, so a draw's luminance / pdf is nearly the map's
  // integral for every draw: a relative spread of 0.33 (drawn from the 256×128 sampling copy
  // alone, the sun filled a sixteenth of its copy texel, the draws there gave 16× or 0, and the
  // spread was 1.28).
  const EnvMap map = testing::ReadCorpusMap({"sun30k", ""});
  const Environment env(map, 1.0, 0.0, {0, 0, 0});
  ASSERT_TRUE(env.HasPeaks());
  Rng rng(3);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const auto s = env.Draw(rng.Uniform(), rng);
    ASSERT_TRUE(s);
    const Vec3 l = env.Radiance(s->direction);
    const double w = (0.2126 * l.x + 0.7152 * l.y + 0.0722 * l.z) / s->pdf;
    sum += w / n;
    sum2 += w * w / n;
  }
  const double spread = std::sqrt(std::max(0.0, sum2 - sum * sum)) / sum;
  std::printf("[figure] sun30k: relative spread of luminance / pdf over next-event draws %.3f\n", spread);
  EXPECT_LT(spread, 0.5);
}

}  // namespace
}  // namespace probebake
