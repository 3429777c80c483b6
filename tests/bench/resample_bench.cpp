// Kernel benchmarks of the conversions: the resampler alone, no file I/O.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "bench_maps.h"
#include "probebake/core/large_buffer.h"
#include "probebake/resample/resample.h"
#include "probebake/sphere/env_map.h"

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

// Six fresh 1 MiB buffers (a 256² RGBA float cube) allocated and written, as every conversion's
// output is: with LargeBufferAllocator's huge pages (arg 1) or plain malloc'd pages (arg 0).
void BM_FreshCubeFaces(benchmark::State& state) {
  constexpr size_t kFloats = size_t(256) * 256 * 4;
  for (auto _ : state) {
    if (state.range(0)) {
      std::vector<std::vector<float, LargeBufferAllocator<float>>> faces(6);
      for (auto& f : faces) f.resize(kFloats, 1.0f);
      benchmark::DoNotOptimize(faces.data());
    } else {
      std::vector<std::vector<float>> faces(6);
      for (auto& f : faces) f.resize(kFloats, 1.0f);
      benchmark::DoNotOptimize(faces.data());
    }
  }
}
BENCHMARK(BM_FreshCubeFaces)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace probebake
