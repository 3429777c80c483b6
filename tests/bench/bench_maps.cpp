#include "bench_maps.h"

#include <cmath>
#include <random>

namespace probebake {

EnvMap SyntheticSky() {
  EnvMap map = MakeEnvMap(Layout::LatLong, 1024, 512);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Image& im = map.faces[0];
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 1024; ++i) {
      float* t = im.Texel(i, j);
      t[0] = t[1] = t[2] = u(rng) * (j < 256 ? 2.0f : 0.3f);
      if (std::abs(i - 700) < 3 && std::abs(j - 250) < 3) t[0] = t[1] = t[2] = 2000.0f;
    }
  return map;
}

}  // namespace probebake
