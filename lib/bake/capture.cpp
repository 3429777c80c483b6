#include "bake/capture.h"

#include <tbb/parallel_for.h>

#include <optional>

namespace probebake {

EnvMap CaptureMap(const BakeWorld& given, const Vec3& at, Layout layout, int width, int height, int samples, uint64_t seed) {
  BakeWorld world = given;
  for (BakeLight& l : world.lights) l.Prepare();
  std::optional<EmitterSampler> emitters;
  if (!world.emitters) world.emitters = &emitters.emplace(world.tracer->GetScene());
  const int grid = std::max(1, int(std::ceil(std::sqrt(double(samples)))));
  EnvMap out = MakeEnvMap(layout, width, height);
  for (int face = 0; face < out.FaceCount(); ++face)
    tbb::parallel_for(0, height, [&](int j) {
      for (int i = 0; i < width; ++i) {
        if (!TexelInDomain(layout, width, height, i, j)) continue;
        Rng rng(StreamSeed(seed, (uint64_t(face) * height + j) * width + i, 0xcab7ull));
        Vec3 sum{0, 0, 0};
        for (int s = 0; s < samples; ++s) {
          const double x = i + ((s % grid) + rng.Uniform()) / grid, y = j + ((s / grid % grid) + rng.Uniform()) / grid;
          const Vec3 d = TexelPointToDirection(layout, width, height, {face, x, y});
          sum += TraceProbeRay(world, at, d, rng).radiance;
        }
        float* t = out.faces[face].Texel(i, j);
        for (int c = 0; c < 3; ++c) t[c] = float(sum[c] / samples);
      }
    });
  return out;
}

}  // namespace probebake
