// Kernel benchmarks of the conversions: the resampler alone, no file I/O.
#include <benchmark/benchmark.h>

#include "bench_maps.h"
#include "resample/resample.h"
#include "sphere/env_map.h"

namespace probebake {
namespace {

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
