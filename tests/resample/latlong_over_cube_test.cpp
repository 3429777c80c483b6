// The lat-long → cube contour integrals (resample/latlong_over_cube.h) against what they must
// equal: each texel's exact solid angle (closed form, sphere/cube.h), the map's own ∫ L dω, a
// constant, and the clipping remap (resample/conservative_remap.h, exact to its chords), at odd
// cube sizes (a pole inside a texel) and even ones (a pole at a corner), 1 to 33.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "resample/conservative_remap.h"
#include "resample/latlong_over_cube.h"
#include "resample/resample.h"
#include "sphere/cube.h"

namespace probebake {
namespace {

EnvMap RandomLatLong(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.5f, 3.0f);  // negative texels too: the remap is linear
  EnvMap map = MakeEnvMap(Layout::LatLong, w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      float* t = map.faces[0].Texel(i, j);
      for (int c = 0; c < 3; ++c) t[c] = u(rng);
    }
  map.faces[0].Texel(w / 3, h - 2)[1] = 30000.0f;  // a one-texel sun near the south pole
  map.faces[0].Texel(w / 2, 0)[0] = 5000.0f;       // and one at the north pole
  return map;
}

TEST(LatLongOverCube, SolidAnglesEnergyAndConstantsAreExactAtEverySize) {
  const EnvMap map = RandomLatLong(96, 48, 7);
  const ChannelIntegral energy = IntegrateSphere(map);
  EnvMap constant = MakeEnvMap(Layout::LatLong, 96, 48);
  for (size_t t = 0; t < constant.faces[0].TexelCount(); ++t)
    for (int c = 0; c < 3; ++c) constant.faces[0].Data()[4 * t + c] = 2.5f;
  for (int n : {1, 2, 3, 4, 5, 8, 17, 32, 33}) {
    const RemapSums sums = LatLongOverCube(map, n), flat = LatLongOverCube(constant, n);
    double total[3] = {0, 0, 0}, worstOmega = 0, worstConstant = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const size_t o = (size_t(f) * n + j) * n + i;
          const double omega = CubeTexelSolidAngle(n, i, j);
          worstOmega = std::max(worstOmega, std::abs(sums.weight[o] / omega - 1.0));
          for (int c = 0; c < 3; ++c) {
            total[c] += sums.sum[3 * o + c];
            worstConstant = std::max(worstConstant, std::abs(flat.sum[3 * o + c] / omega / 2.5 - 1.0));
          }
        }
    EXPECT_LT(worstOmega, 1e-11) << n;
    EXPECT_LT(worstConstant, 1e-7) << n;  // the map holds 2.5f
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(total[c] / energy.rgb[c], 1.0, 1e-11) << n << " channel " << c;
  }
}

TEST(LatLongOverCube, AgreesWithTheClippingRemap) {
  const EnvMap map = RandomLatLong(64, 32, 11);
  double mean = 0;
  const ChannelIntegral energy = IntegrateSphere(map);
  for (double e : energy.rgb) mean += e / (3.0 * kFourPi);
  for (int n : {3, 8, 16, 33}) {
    const RemapSums contour = LatLongOverCube(map, n);
    const RemapSums clipped = ConservativeRemap(map, Layout::Cube, n, n, std::vector<OutputNeed>(size_t(6) * n * n, OutputNeed::Exact), 3e-6);
    double worst = 0;
    for (size_t o = 0; o < contour.weight.size(); ++o)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(contour.sum[3 * o + c] - clipped.sum[3 * o + c]) / (mean * contour.weight[o]));
    std::printf("[figure] 64x32 -> cube %d: contour integrals vs clipping, worst texel difference %.1e of the mean radiance\n", n, worst);
    EXPECT_LT(worst, 1e-3) << n;
  }
}

}  // namespace
}  // namespace probebake
