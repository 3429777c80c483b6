// The roughness chain's accuracy and speed on the real corpus, for the README: for each map, the
// relative RMS of every level (lib/prefilter/chain_error.h) against the exact convolution
// (PrefilterChainReference) and the chain's time in this process, for the default convolution,
// a faster tolerance, and the importance sampler at --samples N; then the median and the worst
// over the maps per level.
//   build/tests/bench/prefilter_accuracy [--size N] [--samples N] [--fast-tolerance T] [--stride S] [MAP...]
// MAP: corpus names (testing::CorpusMaps(): the 18 Poly Haven HDRIs, shared-courtyard,
// shared-studio, shared-sunset, sun30k); none: all of them. The reference costs
// O(texels²): about 10 s per map at 128², minutes at 256²; `--stride 4` computes it (and the
// error) on every 4th row and column of the faces wider than 32 texels only.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "probebake/prefilter/chain_error.h"
#include "probebake/prefilter/prefilter.h"
#include "test_support.h"

namespace probebake {
namespace {

struct Run {
  std::string label;
  PrefilterOptions options;
  std::vector<std::vector<double>> errors;  // [map][level − 1]
  std::vector<double> seconds;              // per map
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int Main(int argc, char** argv) {
  int size = 128, samples = 128, stride = 1;
  double fastTolerance = 4e-3;
  std::vector<std::string> names;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--size" && a + 1 < argc) size = std::atoi(argv[++a]);
    else if (arg == "--samples" && a + 1 < argc) samples = std::atoi(argv[++a]);
    else if (arg == "--fast-tolerance" && a + 1 < argc) fastTolerance = std::atof(argv[++a]);
    else if (arg == "--stride" && a + 1 < argc) stride = std::atoi(argv[++a]);
    else names.push_back(arg);
  }
  std::vector<testing::CorpusMap> maps;
  for (const testing::CorpusMap& m : testing::CorpusMaps())
    if (names.empty() || std::find(names.begin(), names.end(), m.name) != names.end()) maps.push_back(m);
  if (maps.empty()) {
    std::fprintf(stderr, "prefilter_accuracy: no corpus map of those names\n");
    return 2;
  }

  std::vector<Run> runs(3);
  runs[0].label = "default (tolerance " + std::to_string(kDefaultPrefilterTolerance).substr(0, 6) + ")";
  runs[1].label = "tolerance " + std::to_string(fastTolerance).substr(0, 6);
  runs[1].options.tolerance = fastTolerance;
  runs[2].label = "--samples " + std::to_string(samples);
  runs[2].options.samples = samples;
  for (Run& r : runs) r.options.size = size;
  std::vector<double> referenceSeconds;
  using Clock = std::chrono::steady_clock;
  for (const testing::CorpusMap& m : maps) {
    const EnvMap map = testing::ReadCorpusMap(m);
    std::vector<std::vector<EnvMap>> chains;
    for (Run& r : runs) {
      const auto t0 = Clock::now();
      chains.push_back(PrefilterChain(map, r.options));
      r.seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    const auto t0 = Clock::now();
    const std::vector<EnvMap> reference = PrefilterChainReference(chains[0][0], runs[0].options, stride);
    referenceSeconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    for (size_t r = 0; r < runs.size(); ++r) {
      std::vector<double> e;
      for (size_t k = 1; k < reference.size(); ++k) e.push_back(RelativeRmsDifference(chains[r][k], reference[k], stride));
      runs[r].errors.push_back(e);
      std::printf("%-24s %4d²  %-24s %7.3f s  level 1..%zu:", m.name.c_str(), size, runs[r].label.c_str(), runs[r].seconds.back(), e.size());
      for (double x : e) std::printf(" %.4f", x);
      std::printf("\n");
    }
    std::printf("%-24s %4d²  %-24s %7.3f s\n", m.name.c_str(), size, "reference", referenceSeconds.back());
    std::fflush(stdout);
  }
  std::printf("\nover %zu maps at %d² (chain time in this process, median of the maps; reference %.2f s, stride %d):\n", maps.size(), size,
              Median(referenceSeconds), stride);
  for (const Run& r : runs) {
    const size_t levels = r.errors[0].size();
    std::printf("%-24s %7.3f s  median per level:", r.label.c_str(), Median(r.seconds));
    for (size_t k = 0; k < levels; ++k) {
      std::vector<double> v;
      for (const auto& e : r.errors) v.push_back(e[k]);
      std::printf(" %.4f", Median(v));
    }
    std::printf("   worst:");
    for (size_t k = 0; k < levels; ++k) {
      double worst = 0;
      std::string where;
      for (size_t i = 0; i < maps.size(); ++i)
        if (r.errors[i][k] > worst) worst = r.errors[i][k], where = maps[i].name;
      std::printf(" %.4f (%s)", worst, where.c_str());
    }
    std::printf("\n");
  }
  return 0;
}

}  // namespace
}  // namespace probebake

int main(int argc, char** argv) { return probebake::Main(argc, argv); }
