// RGBD (image/rgbd.h) against Babylon.js's packing: the alpha byte is floor(max(255 / peak, 1)),
// decoding inverts encoding to 8-bit precision up to 255, and brighter texels clip at 255.
#include <gtest/gtest.h>

#include <cmath>

#include "probebake/image/rgbd.h"

namespace probebake {
namespace {

TEST(Rgbd, AlphaIsBabylonsScale) {
  EXPECT_EQ(EncodeRgbd(0.5f, 0.2f, 0.1f)[3], 255);  // peak below 1: D = 1
  EXPECT_EQ(EncodeRgbd(2.0f, 1.0f, 0.5f)[3], 127);  // floor(255 / 2)
  EXPECT_EQ(EncodeRgbd(100.0f, 1.0f, 0.5f)[3], 2);  // floor(2.55)
  EXPECT_EQ(EncodeRgbd(300.0f, 1.0f, 0.5f)[3], 1);  // beyond the range: D = 1/255
  EXPECT_EQ(EncodeRgbd(0.0f, 0.0f, 0.0f)[3], 255);
}

TEST(Rgbd, RoundTripHoldsEightBitPrecisionAndClipsAbove255) {
  double worst = 0;
  for (int step = 0; step < 127; ++step) {  // 0.05 · 1.07^k up to 251, below 255
    const double v = 0.05 * std::pow(1.07, step);
    const auto packed = EncodeRgbd(float(v), float(0.5 * v), float(0.25 * v));
    const auto back = DecodeRgbd(packed.data());
    // From 0.05 up, the largest channel's gamma-2.2 code is ≥ 65 of 255: under 2% steps.
    worst = std::max(worst, std::abs(back[0] - v) / v);
    EXPECT_NEAR(back[1], 0.5 * v, 0.03 * v) << v;
  }
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(worst, 1e-4) << "eight bits cannot be exact";
  // Dim texels keep absolute precision: one gamma step near 1e-3 is ~2e-4.
  EXPECT_NEAR(DecodeRgbd(EncodeRgbd(1e-3f, 0, 0).data())[0], 1e-3, 2e-4);
  const auto clipped = EncodeRgbd(1000.0f, 10.0f, 0.0f);
  EXPECT_NEAR(DecodeRgbd(clipped.data())[0], 255.0, 1.0);
  EXPECT_NEAR(DecodeRgbd(clipped.data())[1], 10.0, 0.3);
}

TEST(Rgbd, ImageStoresTheBytesOverTwoFiftyFive) {
  Image im(2, 1);
  im.Texel(0, 0)[0] = 3.0f;
  im.Texel(1, 0)[2] = 0.25f;
  const Image packed = EncodeRgbdImage(im);
  const auto expect = EncodeRgbd(3.0f, 0.0f, 0.0f);
  for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(packed.Texel(0, 0)[c] * 255.0f, float(expect[c]));
  EXPECT_FLOAT_EQ(packed.Texel(1, 0)[3], 1.0f);
}

}  // namespace
}  // namespace probebake
