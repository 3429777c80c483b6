#include "sh_test_support.h"

namespace probebake::testing {

Vec3 RandomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(Vec3{n(rng), n(rng), n(rng)});
}

ShCoeffs RandomCoefficients(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ShCoeffs sh;
  sh.count = count;
  for (int i = 0; i < count; ++i)
    for (double& v : sh.c[i]) v = u(rng);
  for (double& v : sh.c[0]) v = 4.0 + v;
  return sh;
}

}  // namespace probebake::testing
