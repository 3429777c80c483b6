// --coeffs auto's choice (lib/transport/coefficient_choice.h) on probes whose bands are known.
#include <gtest/gtest.h>

#include "probebake/transport/coefficient_choice.h"

namespace probebake {
namespace {

// A probe of mean radiance coefficient 1 with band 2 and band 3 terms of the given sizes.
BakedProbe Probe(double band2, double band3, double noise = 0.0) {
  BakedProbe p;
  p.sh.count = 16;
  p.sh.c[0] = {1, 1, 1};
  p.sh.c[1] = {0.3, 0.3, 0.3};  // band 1 is always kept
  p.sh.c[6] = {band2, band2, band2};
  p.sh.c[12] = {band3, band3, band3};
  p.noise = noise;
  return p;
}

TEST(CoefficientChoice, KeepsTheBandsThatAddMoreThanTheTarget) {
  EXPECT_EQ(ChooseCoefficients({Probe(0.0, 0.0), Probe(0.01, 0.0)}, 0.05).coeffs, 4);
  const CoefficientChoice nine = ChooseCoefficients({Probe(0.2, 0.01), Probe(0.1, 0.0)}, 0.05);
  EXPECT_EQ(nine.coeffs, 9);
  EXPECT_NEAR(nine.band2, 0.2, 1e-12);  // the 95th percentile of two: the larger
  EXPECT_EQ(ChooseCoefficients({Probe(0.01, 0.2)}, 0.05).coeffs, 16);
  // A looser target keeps fewer.
  EXPECT_EQ(ChooseCoefficients({Probe(0.2, 0.1)}, 0.5).coeffs, 4);
}

TEST(CoefficientChoice, NoiseAloneKeepsNoBand) {
  // Band 2 of 0.2 from a probe whose L_0 is 5% noisy: 3 · 0.05 · √5 = 0.34 of it is noise.
  EXPECT_EQ(ChooseCoefficients({Probe(0.2, 0.0, 0.05)}, 0.05).coeffs, 4);
  EXPECT_EQ(ChooseCoefficients({Probe(0.2, 0.0, 0.005)}, 0.05).coeffs, 9);
}

TEST(CoefficientChoice, InvalidProbesAreLeftOut) {
  BakedProbe inside = Probe(0.0, 0.9);
  inside.valid = false;
  EXPECT_EQ(ChooseCoefficients({Probe(0.0, 0.0), inside}, 0.05).coeffs, 4);
}

}  // namespace
}  // namespace probebake
