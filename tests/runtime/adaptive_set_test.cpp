// The runtime's adaptive sets (runtime/include/probebake/runtime/adaptive_set.h) against the
// baker: a set written by formats/probe_file.cpp is read back and sampled, and compared with
// lib's own interpolation (SampleAdaptive) at random points; broken indirection grids fail with
// one line naming the file and the field.
#include <gtest/gtest.h>

#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_file.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>

#include "probebake/transport/adaptive_placement.h"
#include "probebake/formats/probe_file.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace rt = probebake::runtime;

// Cells 2 × 1 × 2 over [−1, 3] × [0, 1] × [0, 2] at levels 0, 1, 2, 1, with random coefficients
// and a few probes invalid (and filled), as BakeAdaptiveProbes lays them out.
AdaptiveProbeSet Synthetic() {
  AdaptiveProbeSet a;
  a.min = {-1, 0, 0};
  a.max = {3, 1, 2};
  a.cells = {2, 1, 2};
  a.maxLevel = 2;
  a.level = {0, 1, 2, 1};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3 size = a.CellSize();
  for (size_t c = 0; c < a.level.size(); ++c) {
    a.first.push_back(uint32_t(a.probes.size()));
    const int side = AdaptiveBlockSide(a.level[c]);
    const int cell[3] = {int(c % 2), 0, int(c / 2)};
    for (int k = 0; k < side; ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
          BakedProbe p;
          const int ijk[3] = {i, j, k};
          for (int ax = 0; ax < 3; ++ax) p.position[ax] = a.min[ax] + (cell[ax] + double(ijk[ax]) / (side - 1)) * size[ax];
          p.sh.count = 9;
          for (int n = 0; n < 9; ++n)
            for (double& v : p.sh.c[n]) v = (n == 0 ? 3.0 : 0.0) + u(rng);
          p.valid = a.probes.size() % 7 != 3;
          p.filled = !p.valid;
          a.probes.push_back(p);
        }
  }
  return a;
}

std::string WriteSynthetic(const testing::TempDir& dir, const AdaptiveProbeSet& a, ProbeBakeResult& result) {
  result.sets = {a.probes};
  std::vector<Vec3> positions;
  for (const BakedProbe& p : a.probes) positions.push_back(p.position);
  ProbeFileContents contents;
  contents.sets = {ProbeSet::Points(positions)};
  contents.result = &result;
  contents.adaptive[0] = &a;
  const std::string path = dir / "adaptive.json";
  WriteProbeFiles(path, contents);
  return path;
}

TEST(RuntimeAdaptiveSet, ReadsWhatTheBakerWroteAndSamplesAsItDoes) {
  const testing::TempDir dir;
  const AdaptiveProbeSet a = Synthetic();
  ProbeBakeResult result;
  const rt::ProbeFile file = rt::ProbeFile::Read(WriteSynthetic(dir, a, result));
  ASSERT_EQ(file.Sets().size(), 1u);
  const rt::ProbeSetInfo& set = file.Sets()[0];
  ASSERT_EQ(set.kind, rt::ProbeSetInfo::Kind::Adaptive);
  EXPECT_EQ(set.count, a.probes.size());
  EXPECT_EQ(set.adaptive.level, a.level);
  EXPECT_EQ(set.adaptive.first, a.first);
  EXPECT_EQ(set.adaptive.cells, a.cells);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-1.5, 3.5), y(-0.2, 1.2), z(-0.2, 2.2);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 p(x(rng), y(rng), z(rng));
    const ShCoeffs want = SampleAdaptive(a, p);
    const rt::ShCoeffs got = file.Sample(0, {p.x, p.y, p.z});
    ASSERT_EQ(got.count, 9);
    for (int i = 0; i < 9; ++i)
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(got.c[i][ch], want.c[i][ch], 1e-6 * (1 + std::abs(want.c[i][ch]))) << n << " " << i;
  }
}

TEST(RuntimeAdaptiveSet, BrokenIndirectionFailsNamingTheField) {
  const testing::TempDir dir;
  const AdaptiveProbeSet a = Synthetic();
  ProbeBakeResult result;
  const std::string path = WriteSynthetic(dir, a, result);
  const nlohmann::json json = nlohmann::json::parse(testing::FileText(path));
  auto expectFailure = [&](const std::function<void(nlohmann::json&)>& edit, const std::string& field) {
    nlohmann::json broken = json;
    edit(broken["sets"][0]);
    std::ofstream(path, std::ios::binary) << broken.dump();
    try {
      rt::ProbeFile::Read(path);
      ADD_FAILURE() << "no error for " << field;
    } catch (const rt::Error& e) {
      EXPECT_NE(std::string(e.what()).find("sets[0]." + field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  expectFailure([](nlohmann::json& s) { s["cell_level"][1] = 2; }, "cell_first");  // a larger block: the next one no longer follows it
  expectFailure([](nlohmann::json& s) { s["cell_level"][0] = 3; }, "cell_level");  // above max_level
  expectFailure([](nlohmann::json& s) { s["cell_first"][1] = 9; }, "cell_first");  // not following the block before
  expectFailure([](nlohmann::json& s) { s["cells"][0] = 3; }, "cell_level");       // more cells than levels
  expectFailure([](nlohmann::json& s) { s.erase("max_level"); }, "max_level");
}

}  // namespace
}  // namespace probebake
