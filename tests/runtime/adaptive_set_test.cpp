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

// Coarse cells 2 × 1 × 2 over [−1, 3] × [0, 1] × [0, 2], bricks of every level as
// BakeAdaptiveProbes lays them out (finer bricks over coarser ones, the indirection grid at the
// level-3 cube, 9 cells per coarse cell along each axis), random coefficients and a few probes
// invalid (and filled). Positions on the lattice of cell / 27.
AdaptiveProbeSet Synthetic() {
  AdaptiveProbeSet a;
  a.min = {-1, 0, 0};
  a.max = {3, 1, 2};
  a.cells = {2, 1, 2};
  a.maxLevel = 3;
  a.subdivision = 9;
  struct Brick {
    int level;
    int origin[3];  // in units of cell / 27
  };
  // Coarse to fine: cell (0,0,0) at level 0; (1,0,0) at level 1; (0,0,1) at level 1 with a level-2
  // cube and a level-3 cube inside that; (1,0,1) at level 1 with two level-2 cubes side by side.
  const Brick bricks[] = {{0, {0, 0, 0}},  {1, {27, 0, 0}},  {1, {0, 0, 27}},  {1, {27, 0, 27}},
                          {2, {9, 0, 36}}, {2, {27, 9, 27}}, {2, {36, 9, 27}}, {3, {12, 3, 39}}};
  const int span[] = {27, 27, 9, 3};  // a brick's cube edge
  const int spacing[] = {27, 9, 3, 1};
  const auto n = a.IndirectionCells();
  std::vector<size_t> owner(size_t(n[0]) * n[1] * n[2], 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<uint32_t> firsts;
  for (size_t b = 0; b < std::size(bricks); ++b) {
    const Brick& br = bricks[b];
    for (int k = br.origin[2] / 3; k < (br.origin[2] + span[br.level]) / 3; ++k)
      for (int j = br.origin[1] / 3; j < (br.origin[1] + span[br.level]) / 3; ++j)
        for (int i = br.origin[0] / 3; i < (br.origin[0] + span[br.level]) / 3; ++i) owner[a.IndirectionIndex(i, j, k)] = b;
    firsts.push_back(uint32_t(a.probes.size()));
    const int side = AdaptiveBrickSide(br.level);
    a.bricksAtLevel[br.level]++;
    for (int k = 0; k < side; ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
          BakedProbe p;
          const int ijk[3] = {i, j, k};
          for (int ax = 0; ax < 3; ++ax) p.position[ax] = a.min[ax] + double(br.origin[ax] + ijk[ax] * spacing[br.level]) / 27.0 * a.CellSize()[ax];
          p.sh.count = 9;
          for (int c = 0; c < 9; ++c)
            for (double& v : p.sh.c[c]) v = (c == 0 ? 3.0 : 0.0) + u(rng);
          p.valid = a.probes.size() % 7 != 3;
          p.filled = !p.valid;
          a.probes.push_back(p);
        }
  }
  for (size_t b : owner) {
    a.level.push_back(uint8_t(bricks[b].level));
    a.first.push_back(firsts[b]);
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
  std::string path = dir / "adaptive.json";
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
  EXPECT_EQ(set.adaptive.subdivision, 9);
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
  expectFailure([](nlohmann::json& s) { s["cell_level"][0] = 2; }, "cell_level");  // one brick named with two levels
  expectFailure(
      [](nlohmann::json& s) {  // all of the first brick's cells: now 4^3, overlapping the next
        for (auto& l : s["cell_level"])
          if (l == 0) l = 1;
      },
      "cell_first");
  expectFailure([](nlohmann::json& s) { s["cell_level"][0] = 4; }, "cell_level");  // above max_level
  expectFailure([](nlohmann::json& s) { s["cell_first"][1] = 9; }, "cell_first");  // a brick not following the one before
  expectFailure([](nlohmann::json& s) { s["cells"][0] = 3; }, "cell_level");       // more cells than levels
  expectFailure([](nlohmann::json& s) { s["subdivision"] = 2; }, "subdivision");   // not a power of 3
  expectFailure([](nlohmann::json& s) { s["subdivision"] = 3; }, "cell_level");    // the level-3 brick is finer than it
  expectFailure([](nlohmann::json& s) { s.erase("max_level"); }, "max_level");
}

}  // namespace
}  // namespace probebake
