#include "bake/capture.h"

#include <tbb/parallel_for.h>

#include <optional>

namespace probebake {

EnvMap CaptureCube(const BakeWorld& given, const Vec3& at, int size, int samples, uint64_t seed) {
  BakeWorld world = given;
  for (BakeLight& l : world.lights) l.Prepare();
  std::optional<EmitterSampler> emitters;
  if (!world.emitters) world.emitters = &emitters.emplace(world.tracer->GetScene());
  const int grid = std::max(1, int(std::ceil(std::sqrt(double(samples)))));
  EnvMap out = MakeEnvMap(Layout::Cube, size, size);
  for (int face = 0; face < 6; ++face)
    tbb::parallel_for(0, size, [&](int j) {
      for (int i = 0; i < size; ++i) {
        Rng rng(StreamSeed(seed, (uint64_t(face) * size + j) * size + i, 0xcab7ull));
        Vec3 sum{0, 0, 0};
        for (int s = 0; s < samples; ++s) {
          const double x = i + ((s % grid) + rng.Uniform()) / grid, y = j + ((s / grid % grid) + rng.Uniform()) / grid;
          const Vec3 d = TexelPointToDirection(Layout::Cube, size, size, {face, x, y});
          sum += TraceProbeRay(world, at, d, rng).radiance;
        }
        float* t = out.faces[face].Texel(i, j);
        for (int c = 0; c < 3; ++c) t[c] = float(sum[c] / samples);
      }
    });
  return out;
}

}  // namespace probebake
