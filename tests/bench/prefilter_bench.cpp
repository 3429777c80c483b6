// The GGX chain's error against time: the shipped 1024×512 map to a 64² chain (5 levels) by the
// importance sampler at a growing sample count (0: the default convolution), each run's relative
// RMS against the exact convolution as counters (rms1 … rms4 per level), and the 256² chain by the
// convolution (0) and at 64 and 128 samples. `--benchmark_filter=Prefilter`. The corpus-wide
// figures come from prefilter_accuracy.cpp.
#include <benchmark/benchmark.h>

#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/prefilter/chain_error.h"
#include "probebake/prefilter/prefilter.h"

namespace probebake {
namespace {

const EnvMap& Courtyard() {
  static const EnvMap map = [] {
    LoadedEnvMap m = ReadEnvMap(PROBEBAKE_SOURCE_DIR "/examples/courtyard.exr", {});
    std::vector<std::string> warnings;
    SanitizeTexels(m.map.faces, "courtyard", NanPolicy::Zero, warnings);
    return m.map;
  }();
  return map;
}

void BM_PrefilterChain64ErrorVsSamples(benchmark::State& state) {
  PrefilterOptions o;
  o.size = 64;
  o.samples = int(state.range(0));
  static const std::vector<EnvMap> reference = [] {
    PrefilterOptions r;
    r.size = 64;
    return PrefilterChainReference(PrefilterChain(Courtyard(), r)[0], r);
  }();
  std::vector<EnvMap> chain;
  for (auto _ : state) chain = PrefilterChain(Courtyard(), o);
  for (size_t k = 1; k < chain.size(); ++k) state.counters["rms" + std::to_string(k)] = RelativeRmsDifference(chain[k], reference[k]);
}
BENCHMARK(BM_PrefilterChain64ErrorVsSamples)
    ->Arg(0)
    ->Arg(16)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PrefilterChain256(benchmark::State& state) {
  PrefilterOptions o;
  o.size = 256;
  o.samples = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(PrefilterChain(Courtyard(), o));
}
BENCHMARK(BM_PrefilterChain256)->Arg(0)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace probebake
