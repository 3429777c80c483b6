// Projection of maps with closed-form coefficients, in several layouts.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "sh/projection.h"
#include "sh_test_support.h"

namespace probebake {
namespace {

double MaxRelativeError(const ShCoeffs& got, const ShCoeffs& want) {
  double scale = 0, err = 0;
  for (int i = 0; i < want.count; ++i)
    for (int c = 0; c < 3; ++c) {
      scale = std::max(scale, std::abs(want.c[i][c]));
      err = std::max(err, std::abs(got.c[i][c] - want.c[i][c]));
    }
  return err / scale;
}

struct Shape {
  Layout layout;
  int w, h;
};
const Shape kShapes[] = {{Layout::Cube, 256, 256}, {Layout::LatLong, 1024, 512}};

TEST(ShProjection, BandLimitedMapGivesItsCoefficients) {
  std::mt19937 rng(3);
  for (int count : {4, 9, 16}) {
    const ShCoeffs want = testing::RandomCoefficients(count, rng);
    for (const Shape& s : kShapes) {
      const EnvMap map = testing::MapOf(s.layout, s.w, s.h, [&](const Vec3& d) { return EvaluateSh(want, d); });
      const ShCoeffs got = ProjectEnvMap(map, count);
      const double e = MaxRelativeError(got, want);
      std::printf("[figure] band-limited %d coefficients from %s %dx%d: max relative error %.2e\n", count, LayoutName(s.layout), s.w, s.h, e);
      EXPECT_LT(e, 1e-6) << count << " " << LayoutName(s.layout);
    }
  }
}

}  // namespace
}  // namespace probebake
