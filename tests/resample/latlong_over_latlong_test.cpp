// The separable lat-long resize (resample/latlong_over_latlong.h) against the clipping remap
// (resample/conservative_remap.h, whose lat-long pieces are exact rectangles of the chart) and the
// map's own ∫ L dω, at reductions and enlargements by whole and fractional factors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "probebake/resample/conservative_remap.h"
#include "probebake/resample/latlong_over_latlong.h"
#include "probebake/resample/resample.h"

namespace probebake {
namespace {

TEST(LatLongOverLatLong, AgreesWithTheClippingRemapAndConservesEnergy) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.5f, 3.0f);
  EnvMap map = MakeEnvMap(Layout::LatLong, 64, 32);
  for (size_t t = 0; t < map.faces[0].TexelCount(); ++t)
    for (int c = 0; c < 3; ++c) map.faces[0].Data()[4 * t + c] = u(rng);
  map.faces[0].Texel(40, 1)[2] = 30000.0f;  // a one-texel sun by the pole
  const ChannelIntegral energy = IntegrateSphere(map);
  const int sizes[][2] = {{64, 32}, {32, 16}, {24, 12}, {7, 3}, {100, 50}, {128, 64}};
  for (const auto& [w, h] : sizes) {
    EnvMap out = MakeEnvMap(Layout::LatLong, w, h);
    LatLongOverLatLong(map, out);
    const RemapSums clipped = ConservativeRemap(map, Layout::LatLong, w, h, std::vector<OutputNeed>(size_t(w) * h, OutputNeed::Exact), 3e-6);
    double worst = 0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        for (int c = 0; c < 3; ++c) {
          const size_t o = size_t(j) * w + i;
          worst = std::max(worst, std::abs(out.faces[0].Texel(i, j)[c] - clipped.sum[3 * o + c] / clipped.weight[o]) / 30000.0);
        }
    const ChannelIntegral e = IntegrateSphere(out);
    std::printf("[figure] 64x32 -> latlong %dx%d: worst texel difference from the clipping %.1e of the brightest, energy drift %.1e\n", w, h, worst,
                e.rgb[2] / energy.rgb[2] - 1.0);
    EXPECT_LT(worst, 1e-6) << w << "x" << h;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.rgb[c] / energy.rgb[c], 1.0, 1e-7) << w << "x" << h << " channel " << c;
  }
}

}  // namespace
}  // namespace probebake
