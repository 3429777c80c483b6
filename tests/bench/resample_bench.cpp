// Kernel benchmarks of the conversions: the resampler alone, no file I/O.
#include <benchmark/benchmark.h>

#include <random>

#include "resample/resample.h"
#include "sphere/env_map.h"

namespace probebake {
namespace {

// A noisy 1024×512 lat-long with a small very bright "sun": what real HDRIs look like to the filter.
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

void BM_LatLongToCube256(benchmark::State& state) {
  const EnvMap sky = SyntheticSky();
  for (auto _ : state) benchmark::DoNotOptimize(Resample(sky, Layout::Cube, 256, 256));
  state.SetItemsProcessed(state.iterations() * 6 * 256 * 256);
}
BENCHMARK(BM_LatLongToCube256)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SmallLatLongToCube64(benchmark::State& state) {
  const EnvMap sky = Resample(SyntheticSky(), Layout::LatLong, 256, 128);
  for (auto _ : state) benchmark::DoNotOptimize(Resample(sky, Layout::Cube, 64, 64));
  state.SetItemsProcessed(state.iterations() * 6 * 64 * 64);
}
BENCHMARK(BM_SmallLatLongToCube64)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CubeToLatLong(benchmark::State& state) {
  const EnvMap cube = Resample(SyntheticSky(), Layout::Cube, 256, 256);
  for (auto _ : state) benchmark::DoNotOptimize(Resample(cube, Layout::LatLong, 1024, 512));
  state.SetItemsProcessed(state.iterations() * 1024 * 512);
}
BENCHMARK(BM_CubeToLatLong)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LatLongToMirrorBall(benchmark::State& state) {
  const EnvMap sky = SyntheticSky();
  for (auto _ : state) benchmark::DoNotOptimize(Resample(sky, Layout::MirrorBall, 512, 512));
  state.SetItemsProcessed(state.iterations() * 512 * 512);
}
BENCHMARK(BM_LatLongToMirrorBall)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace probebake
