// The lat-long → cube contour integrals (resample/latlong_over_cube.h) against what they must
// equal: each texel's exact solid angle (closed form, sphere/cube.h), the map's own ∫ L dω, a
// constant, and the clipping remap (resample/conservative_remap.h, exact to its chords), at odd
// cube sizes (a pole inside a texel) and even ones (a pole at a corner), 1 to 33.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "probebake/resample/conservative_remap.h"
#include "probebake/resample/latlong_over_cube.h"
#include "probebake/resample/resample.h"
#include "probebake/sphere/cube.h"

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
    EnvMap cube = MakeEnvMap(Layout::Cube, n, n), flat = MakeEnvMap(Layout::Cube, n, n);
    std::vector<double> omega;
    LatLongOverCube(map, cube, &omega);
    LatLongOverCube(constant, flat);
    double total[3] = {0, 0, 0}, worstOmega = 0, worstConstant = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double exact = CubeTexelSolidAngle(n, i, j);
          worstOmega = std::max(worstOmega, std::abs(omega[(size_t(f) * n + j) * n + i] / exact - 1.0));
          for (int c = 0; c < 3; ++c) {
            total[c] += double(cube.faces[f].Texel(i, j)[c]) * exact;
            worstConstant = std::max(worstConstant, std::abs(flat.faces[f].Texel(i, j)[c] / 2.5 - 1.0));
          }
        }
    EXPECT_LT(worstOmega, 1e-11) << n;
    EXPECT_LT(worstConstant, 1e-7) << n;  // float output
    // The means are floats: their integral is exact to float rounding.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(total[c] / energy.rgb[c], 1.0, 1e-7) << n << " channel " << c;
  }
}

TEST(LatLongOverCube, AgreesWithTheClippingRemap) {
  // The clipping's outlines leave slivers of up to ~3e-6 of an input texel (edgeTolerance) to the
  // wrong neighbour: its texels are off by that share of the brightest input texel (here the sun).
  const EnvMap map = RandomLatLong(64, 32, 11);
  const double brightest = 30000.0;
  for (int n : {3, 8, 16, 33}) {
    EnvMap cube = MakeEnvMap(Layout::Cube, n, n);
    LatLongOverCube(map, cube);
    const RemapSums clipped = ConservativeRemap(map, Layout::Cube, n, n, std::vector<OutputNeed>(size_t(6) * n * n, OutputNeed::Exact), 3e-6);
    double worst = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const size_t o = (size_t(f) * n + j) * n + i;
          for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(cube.faces[f].Texel(i, j)[c] - clipped.sum[3 * o + c] / clipped.weight[o]) / brightest);
        }
    std::printf("[figure] 64x32 -> cube %d: contour integrals vs clipping, worst texel difference %.1e of the brightest texel\n", n, worst);
    EXPECT_LT(worst, 1e-6) << n;
  }
}

}  // namespace
}  // namespace probebake
