#include "probebake/transport/capture.h"

#include <tbb/parallel_for.h>

#include <vector>

#include "probebake/core/multi_jitter.h"

namespace probebake {

EnvMap CaptureMap(const BakeWorld& given, const Vec3& at, Layout layout, int width, int height, int samples, uint64_t seed) {
  BakeWorld world = given;
  const WorldLights lights(world);
  EnvMap out = MakeEnvMap(layout, width, height);
  for (int face = 0; face < out.FaceCount(); ++face)
    tbb::parallel_for(0, height, [&](int j) {
      // A row's paths traced together (TraceProbeRays), each with its own stream.
      std::vector<int> texels;
      std::vector<Vec3> dirs;
      std::vector<Rng> rngs;
      for (int i = 0; i < width; ++i) {
        if (!TexelInDomain(layout, width, height, i, j)) continue;
        texels.push_back(i);
        const uint64_t texel = (uint64_t(face) * height + j) * width + i;
        // Stratified in s and in t separately, not only on a grid of cells: an outline along a
        // face's axis (a lamp's, a window's) then crosses one point's stratum, not a column of them.
        Rng jitter(StreamSeed(seed, texel, 0xcab7ull));
        const MultiJitter pattern(samples, jitter);
        const StreamSeeds pathSeeds(seed ^ 0xcab7ull, texel);
        for (int s = 0; s < samples; ++s) {
          const Vec2 p = pattern.Point(s, jitter);
          dirs.push_back(TexelPointToDirection(layout, width, height, {face, i + p.x, j + p.y}));
          rngs.emplace_back(pathSeeds(uint64_t(s)));
        }
      }
      std::vector<ProbeRayResult> results(dirs.size());
      TraceProbeRays(world, at, dirs, rngs, results);
      for (size_t t = 0; t < texels.size(); ++t) {
        Vec3 sum{0, 0, 0};
        for (int s = 0; s < samples; ++s) sum += results[t * samples + s].radiance;
        float* texel = out.faces[face].Texel(texels[t], j);
        for (int c = 0; c < 3; ++c) texel[c] = float(sum[c] / samples);
      }
    });
  return out;
}

}  // namespace probebake
