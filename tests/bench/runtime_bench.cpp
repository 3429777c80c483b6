// The runtime library's costs (README "Runtime library"): reading a probe file, sampling it, and
// sampling a roughness chain. build/tests/bench/runtime_bench
#include <benchmark/benchmark.h>

#include <probebake/runtime/cube_chain.h>
#include <probebake/runtime/probe_file.h>

#include <filesystem>
#include <random>

#include "probebake/transport/probe_set.h"
#include "probebake/formats/ktx2.h"
#include "probebake/formats/probe_file.h"

namespace probebake {
namespace {

namespace rt = probebake::runtime;

// A 32×16×32 grid (16,384 probes, 9 coefficients, raw), one probe in 16 invalid; written once.
const std::string& ProbeFilePath() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / "probebake_runtime_bench";
    std::filesystem::create_directories(dir);
    std::vector<ProbeSet> sets = {ProbeSet::Grid({-8, 0, -8}, {8, 4, 8}, {32, 16, 32})};
    ProbeBakeResult result;
    result.sets.emplace_back(sets[0].Count());
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    for (size_t k = 0; k < sets[0].Count(); ++k) {
      BakedProbe& b = result.sets[0][k];
      b.position = sets[0].Position(k);
      b.valid = k % 16 != 5;
      b.filled = !b.valid;
      b.sh.count = 9;
      for (int i = 0; i < 9; ++i)
        for (double& v : b.sh.c[i]) v = u(rng);
    }
    ProbeFileContents contents;
    contents.sets = sets;
    contents.result = &result;
    std::string p = (dir / "grid.json").string();
    WriteProbeFiles(p, contents);
    return p;
  }();
  return path;
}

void BM_RuntimeReadProbeFile(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(rt::ProbeFile::Read(ProbeFilePath()).ProbeCount());
  state.SetItemsProcessed(state.iterations() * 32 * 16 * 32);
}
BENCHMARK(BM_RuntimeReadProbeFile)->Unit(benchmark::kMillisecond);

void BM_RuntimeSampleIrradiance(benchmark::State& state) {
  const rt::ProbeFile file = rt::ProbeFile::Read(ProbeFilePath());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-9, 9);
  std::vector<rt::Vec3> points(1024);
  for (auto& p : points) p = {u(rng), u(rng) * 0.3 + 2, u(rng)};
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(file.Irradiance(0, points[k & 1023], {0, 1, 0}));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RuntimeSampleIrradiance);

void BM_RuntimeChainSample(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "probebake_runtime_bench" / "chain.ktx2";
  Texture t;
  t.width = t.height = 64;
  t.faceCount = 6;
  t.metadata["probebake.roughness"] = "level k of 5: perceptual roughness r = k/4, GGX alpha = r^2";
  for (int l = 0; l < 5; ++l) t.levels.push_back(std::vector<Image>(6, Image(64 >> l, 64 >> l)));
  WriteKtx2(path.string(), t);
  const rt::CubeChain chain = rt::CubeChain::Read(path.string());
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  std::vector<rt::Vec3> dirs(1024);
  for (auto& d : dirs) d = {n(rng), n(rng), n(rng)};
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(chain.Sample(dirs[k & 1023], double(k & 255) / 255.0));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RuntimeChainSample);

}  // namespace
}  // namespace probebake
