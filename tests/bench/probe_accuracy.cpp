// The probe bake's accuracy at default settings over the whole corpus (testing::CorpusMaps(): 18
// Poly Haven HDRIs, the three maps of ../shared/data and the 30,000-nit one-texel sun) on both
// scenes of tests/bake/real_scenes.h (an open city block, a room lit through an opening and a
// doorway), against a reference traced as paths without the surface cache (independent of the
// cache's bias), the estimator that ProbeSky.EstimatorAgreesWithThePlainSumOfTheRaysAtHighRayCounts
// checks against the plain sum of the rays: 65,536 rays per probe in the city (64× the default;
// the first argument changes it) and 4× that, 262,144, in the room, whose sunlit patches and lamps
// seen through the opening converge slower. The second argument sets the cache's gather rays
// (default: the setting's default; 0 measures the bake without the cache).
// Per map and scene: the median and worst over 6 probes × 4 seeds of the RMS coefficient error
// relative to |L_0| (9 coefficients), of the bake and of the plain sum Σ L(d_k) Y(d_k) 4π/N of the
// same 1024 rays (the estimator before the sky's projection); then the corpus-wide median and
// worst, and per scene the noise estimate against the true error of L_0 (RMS over its bakes). About 5-40 s on 2 busy cores, a few
// minutes the first time:
//   [PROBE_ACCURACY_REFERENCES=DIR] [PROBE_ACCURACY_NOISE_TARGET=E] build/tests/bench/probe_accuracy [REFERENCE_RAYS [CACHE_RAYS [MAPS]]]
// (MAPS: a comma-separated list of corpus names to restrict the sweep to; DIR: a folder where the
// references are stored by map, scene and rays on the first run and read back on the next, so
// that A/B runs of the estimator do not bake them again; E: bake under --noise-target E, from 1024
// rays up to the default cap, to check the noise estimate where probes take different counts.)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bake/probe_accuracy.h"
#include "bake/real_scenes.h"
#include "test_support.h"

using namespace probebake;

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double Worst(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

// The reference bake of one map and scene: read from PROBE_ACCURACY_REFERENCES (a folder) when
// a run has stored it there, else baked (and stored, when the folder is named).
std::vector<BakedProbe> Reference(const BakeWorld& world, const ProbeSet& set, const ProbeBakeSettings& s, const std::string& key) {
  const char* folder = std::getenv("PROBE_ACCURACY_REFERENCES");
  const std::string path = folder ? std::string(folder) + "/" + key + "-" + std::to_string(s.rays) + ".bin" : "";
  std::vector<BakedProbe> probes(set.Count());
  if (FILE* f = folder ? std::fopen(path.c_str(), "rb") : nullptr) {
    bool ok = true;
    for (BakedProbe& p : probes) {
      p.sh.count = 9;
      for (int i = 0; i < 9; ++i) ok = ok && std::fread(p.sh.c[i].data(), sizeof(double), 3, f) == 3;
    }
    std::fclose(f);
    if (ok) return probes;
  }
  probes = BakeProbes(world, {set}, s).sets[0];
  if (FILE* f = folder ? std::fopen(path.c_str(), "wb") : nullptr) {
    for (const BakedProbe& p : probes)
      for (int i = 0; i < 9; ++i) std::fwrite(p.sh.c[i].data(), sizeof(double), 3, f);
    std::fclose(f);
  }
  return probes;
}

}  // namespace

int main(int argc, char** argv) {
  // The room's reference converges slower (its sunlit patches and the lamps through its opening):
  // 4× the city's rays.
  const int referenceRays = argc > 1 ? std::atoi(argv[1]) : 65536;
  const int cacheRays = argc > 2 ? std::atoi(argv[2]) : ProbeBakeSettings{}.cacheRays;
  const std::string only = argc > 3 ? "," + std::string(argv[3]) + "," : "";
  const int seeds = 4;
  const char* target = std::getenv("PROBE_ACCURACY_NOISE_TARGET");
  const double noiseTarget = target ? std::atof(target) : 0.0;
  std::vector<double> all[2], plainAll[2];
  double noise2[2] = {0, 0}, error2[2] = {0, 0};
  std::printf("%-28s %-5s %9s %9s %9s %9s\n", "map", "scene", "median", "worst", "plain med", "plain wst");
  for (const testing::CorpusMap& c : testing::CorpusMaps()) {
    if (!only.empty() && only.find("," + c.name + ",") == std::string::npos) continue;
    const EnvMap map = testing::ReadCorpusMap(c);
    for (int scene = 0; scene < 2; ++scene) {
      const testing::SkyWorld w(scene == 0 ? testing::CityBlock() : testing::WindowedFlat(), Environment(map, 1.0, 0.0, {0, 0, 0}));
      const std::vector<Vec3> points = scene == 0 ? testing::CityProbes() : testing::FlatProbes();
      const ProbeSet set = ProbeSet::Points(points);
      ProbeBakeSettings s;
      s.rays = scene == 0 ? referenceRays : 4 * referenceRays;
      s.seed = 99;
      s.cacheRays = 0;
      const auto reference = Reference(w.world, set, s, c.name + (scene == 0 ? "-city" : "-flat"));
      std::vector<double> errors, plain;
      s.rays = 1024;
      s.cacheRays = cacheRays;
      s.noiseTarget = noiseTarget;
      for (int seed = 1; seed <= seeds; ++seed) {
        s.seed = uint64_t(seed);
        const auto got = BakeProbes(w.world, {set}, s).sets[0];
        for (size_t p = 0; p < points.size(); ++p) {
          errors.push_back(testing::RelativeRmsError(got[p].sh, reference[p].sh));
          plain.push_back(testing::RelativeRmsError(testing::PlainProbeSum(w.world, points[p], s.rays, s.seed, p), reference[p].sh));
          noise2[scene] += got[p].noise * got[p].noise;
          error2[scene] += std::pow(testing::ShLuminance(got[p].sh.c[0]) / testing::ShLuminance(reference[p].sh.c[0]) - 1.0, 2);
        }
      }
      std::printf("%-28s %-5s %8.2f%% %8.2f%% %8.2f%% %8.2f%%\n", c.name.c_str(), scene == 0 ? "city" : "flat", 100 * Median(errors),
                  100 * Worst(errors), 100 * Median(plain), 100 * Worst(plain));
      std::fflush(stdout);
      all[scene].insert(all[scene].end(), errors.begin(), errors.end());
      plainAll[scene].insert(plainAll[scene].end(), plain.begin(), plain.end());
    }
  }
  for (int scene = 0; scene < 2; ++scene)
    std::printf("corpus, %s (%zu probe bakes): median %.2f%%, worst %.2f%%; plain sum median %.2f%%, worst %.2f%%\n", scene == 0 ? "city" : "flat",
                all[scene].size(), 100 * Median(all[scene]), 100 * Worst(all[scene]), 100 * Median(plainAll[scene]), 100 * Worst(plainAll[scene]));
  for (int scene = 0; scene < 2; ++scene) {
    const double count = double(std::max<size_t>(1, all[scene].size()));
    std::printf("%s: noise estimate %.4f against the true relative error of L_0 %.4f (RMS over its bakes): %.2fx\n", scene == 0 ? "city" : "flat",
                std::sqrt(noise2[scene] / count), std::sqrt(error2[scene] / count), std::sqrt(noise2[scene] / error2[scene]));
  }
  return 0;
}
