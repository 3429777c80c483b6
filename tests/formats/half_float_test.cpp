// FloatsToHalves (formats/half_float.h) against Imath::half, whichever path this CPU takes: every
// half's own value, the values one float ulp either side of each, the midpoints between adjacent
// halves (ties to even), overflow, denormals and a million random bit patterns.
#include <gtest/gtest.h>

#include <Imath/half.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "probebake/formats/half_float.h"

namespace probebake {
namespace {

float FromBits(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
uint32_t Bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

TEST(HalfFloat, SameBitsAsImath) {
  std::printf("[figure] half conversion by F16C: %s\n", HalvesUseF16c() ? "yes" : "no (Imath)");
  std::vector<float> in;
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const float f = float(Imath::half(Imath::half::FromBits, uint16_t(h)));
    if (std::isnan(f)) continue;
    in.push_back(f);
    if (std::isfinite(f)) {
      in.push_back(FromBits(Bits(f) + 1));
      if (Bits(f) & 0x7fffffffu) in.push_back(FromBits(Bits(f) - 1));
      const float next = float(Imath::half(Imath::half::FromBits, uint16_t(h + 1)));
      if (std::isfinite(next) && (h & 0x7fff) != 0x7bff) in.push_back(0.5f * (f + next));  // the tie between them
    }
  }
  for (float f : {65504.0f, 65519.99f, 65520.0f, 1e9f, -1e9f, 5.96e-8f, 2.98e-8f, 2.97e-8f, 1e-10f, INFINITY, -INFINITY, -0.0f}) in.push_back(f);
  std::mt19937 rng(7);
  for (int k = 0; k < 1000000; ++k) {
    const float f = FromBits(uint32_t(rng()));
    if (!std::isnan(f)) in.push_back(f);
  }
  std::vector<uint16_t> got(in.size());
  FloatsToHalves(in.data(), in.size(), got.data());
  size_t mismatches = 0;
  for (size_t k = 0; k < in.size(); ++k)
    if (got[k] != Imath::half(in[k]).bits() && ++mismatches < 10)
      ADD_FAILURE() << in[k] << " (bits " << std::hex << Bits(in[k]) << "): " << got[k] << " vs Imath " << Imath::half(in[k]).bits();
  EXPECT_EQ(mismatches, 0u) << "of " << in.size();
  // NaN stays NaN.
  const float nan = std::nanf("");
  uint16_t h;
  FloatsToHalves(&nan, 1, &h);
  EXPECT_TRUE(std::isnan(float(Imath::half(Imath::half::FromBits, h))));
}

}  // namespace
}  // namespace probebake
