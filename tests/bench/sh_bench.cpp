// Kernel benchmarks of the SH library: projection of a 1024×512 lat-long and a 256² cube at 9 and
// 16 coefficients (all cores, and one thread as the single-threaded peers run), and the auto window.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "bench_maps.h"
#include "probebake/resample/resample.h"
#include "probebake/sh/projection.h"
#include "probebake/sh/window.h"

namespace probebake {
namespace {

void BM_ShProjectLatLong(benchmark::State& state) {
  const EnvMap sky = SyntheticSky();
  const int coeffs = int(state.range(0));
  std::optional<tbb::global_control> oneThread;
  if (state.range(1) == 1) oneThread.emplace(tbb::global_control::max_allowed_parallelism, 1);
  for (auto _ : state) benchmark::DoNotOptimize(ProjectEnvMap(sky, coeffs));
  state.SetItemsProcessed(state.iterations() * 1024 * 512);
}
// Arguments: coefficients, threads (0 = all).
BENCHMARK(BM_ShProjectLatLong)->Args({9, 0})->Args({16, 0})->Args({9, 1})->Args({16, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ShProjectCube256(benchmark::State& state) {
  const EnvMap cube = Resample(SyntheticSky(), Layout::Cube, 256, 256);
  for (auto _ : state) benchmark::DoNotOptimize(ProjectEnvMap(cube, int(state.range(0))));
  state.SetItemsProcessed(state.iterations() * 6 * 256 * 256);
}
BENCHMARK(BM_ShProjectCube256)->Arg(9)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ShAutoWindow(benchmark::State& state) {
  const ShCoeffs sh = ProjectEnvMap(SyntheticSky(), int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ApplyShWindow(sh, ShWindow::Auto));
}
BENCHMARK(BM_ShAutoWindow)->Arg(9)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace probebake
