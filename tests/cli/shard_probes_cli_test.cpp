// A probe bake split over processes as a scheduler runs it: `probes --shard K/N` in separate
// processes, then `merge`, must write the bytes of the one-process bake (the probe file, its
// binary, the --ktx2 textures and the --preview), with invalid probes filled from neighbours
// that other shards baked; foreign and missing parts are refused by name; a rerun shard writes
// the same part.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/shard_runs.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunProbebake;
using testing::TempDir;

// Every file of a folder, by name.
std::map<std::string, std::string> Files(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(folder)) files[e.path().filename().string()] = testing::FileText(e.path().string());
  return files;
}

class ShardProbes : public ::testing::Test {
 protected:
  // The example room (its grid has probes inside furniture, relocated) and a point list with two
  // probes inside furniture (filled from the nearest valid one), at few rays.
  const std::string room = "probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --bake " +
                           Quote(testing::SourcePath("examples/room_bake.json")) + " --rays 32 -q";
  const std::string roomAndPoints = room + " --points '-0.85,0.3,-1.32;0.5,2,0.3;0.85,0.3,1.32;1.5,2.5,-2'";

  TempDir dir;
};

TEST_F(ShardProbes, MergedShardsEqualTheOneProcessBake) {
  struct Case {
    std::string args;
    std::vector<int> shards;
  };
  const std::vector<Case> cases = {
      {roomAndPoints + " --ktx2", {1, 3, 7}},
      // A fine grid mostly inside furniture (relocated, or filled over grid neighbours), 16
      // coefficients in a preset that scales them, and a noise target (probes baked again with
      // more rays).
      {room + " --grid -1.1,0.1,-1.6:-0.6,0.6,-1.0:4,3,4 --coeffs 16 --convention unity --noise-target 0.05 --max-rays 64", {3}},
  };
  for (size_t c = 0; c < cases.size(); ++c) {
    const fs::path whole = dir / ("whole" + std::to_string(c));
    fs::create_directories(whole);
    const auto one =
        RunProbebake(cases[c].args + " --preview " + Quote((whole / "room.png").string()) + " -o " + Quote((whole / "room.json").string()));
    ASSERT_EQ(one.exitCode, 0) << one.err;
    const auto want = Files(whole);
    ASSERT_GE(want.size(), 3u);
    // Some probes were filled: what merge must do with other shards' probes.
    const std::string json = want.at("room.json");
    const size_t filled = json.find("\"filled\": [");
    ASSERT_NE(filled, std::string::npos);
    EXPECT_NE(json.substr(filled, json.find(']', filled) - filled).find("true"), std::string::npos) << "no probe was filled";
    for (int n : cases[c].shards) {
      const fs::path merged = dir / ("merged" + std::to_string(c) + "_" + std::to_string(n));
      fs::create_directories(merged);
      const std::string tag = "c" + std::to_string(c) + "n" + std::to_string(n);
      const auto parts = testing::RunShards(cases[c].args + " --preview " + Quote((merged / "room.png").string()), n, dir, tag);
      const auto m = RunProbebake("merge" + testing::JoinedPaths(parts) + " -o " + Quote((merged / "room.json").string()));
      ASSERT_EQ(m.exitCode, 0) << m.err;
      const auto got = Files(merged);
      EXPECT_EQ(got.size(), want.size()) << n << " shards";
      for (const auto& [name, bytes] : want) {
        ASSERT_TRUE(got.count(name)) << name << " missing after merging " << n << " shards";
        EXPECT_TRUE(got.at(name) == bytes) << name << " differs after merging " << n << " shards of case " << c;
      }
    }
  }
}

// A part holds the probes as baked, before filling (which needs other shards' probes).
TEST_F(ShardProbes, AShardHoldsRawProbesAndARerunWritesTheSameBytes) {
  const std::string a = dir / "a.part", b = dir / "b.part";
  ASSERT_EQ(RunProbebake(roomAndPoints + " --shard 2/3 -o " + Quote(a)).exitCode, 0);
  ASSERT_EQ(RunProbebake(roomAndPoints + " --shard 2/3 -j1 -o " + Quote(b)).exitCode, 0);
  const std::string text = testing::FileText(a);
  EXPECT_EQ(text, testing::FileText(b));
  EXPECT_EQ(text.rfind("{\"probebake_part\":1,\"command\":\"probes\"", 0), 0u) << text.substr(0, 200);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + (124 - 2 + 2) / 3);  // header, probes 2, 5, ... of 124
  EXPECT_NE(text.find("\"valid\":false"), std::string::npos);                    // the raw result: invalid, not yet filled
}

TEST_F(ShardProbes, ForeignMissingAndRefusedPartsAreNamed) {
  auto parts = testing::RunShards(roomAndPoints, 3, dir, "p");
  std::sort(parts.begin(), parts.end());
  const std::string out = dir / "out.json";

  auto r = RunProbebake("merge " + Quote(parts[0]) + " " + Quote(parts[2]) + " -o " + Quote(out));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("shard 1 of 3 missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = RunProbebake("merge --missing " + Quote(parts[0]) + " " + Quote(parts[2]));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "1\n");

  // Another seed is another bake.
  const std::string foreign = dir / "foreign.part";
  ASSERT_EQ(RunProbebake(roomAndPoints + " --seed 2 --shard 1/3 -o " + Quote(foreign)).exitCode, 0);
  r = RunProbebake("merge " + Quote(parts[0]) + " " + Quote(foreign) + " " + Quote(parts[2]) + " -o " + Quote(out));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(foreign + "' belongs to another batch"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  // A part cut short: merge names it and the shard to rerun.
  const std::string cut = dir / "cut.part";
  const std::string text = testing::FileText(parts[1]);
  std::ofstream(cut, std::ios::binary) << text.substr(0, text.rfind('\n', text.size() - 2) + 1);
  r = RunProbebake("merge " + Quote(parts[0]) + " " + Quote(cut) + " " + Quote(parts[2]) + " -o " + Quote(out));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(cut + "' lacks item"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rerun shard 1/3"), std::string::npos) << r.err;

  // Probe parts merge to a probe file only; --store does not split.
  r = RunProbebake("merge" + testing::JoinedPaths(parts));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("-o NAME.json"), std::string::npos) << r.err;
  r = RunProbebake("merge" + testing::JoinedPaths(parts) + " -o " + Quote(dir / "out.txt"));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find(".json"), std::string::npos) << r.err;
  r = RunProbebake(room + " --store cube --shard 0/2 -o " + Quote(dir / "s.part"));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--store"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.part"));
}

// examples/distributed/probes_parallel.sh, as the README gives it: GNU parallel runs the shards.
TEST_F(ShardProbes, TheGnuParallelExampleGivesTheOneProcessBake) {
  ASSERT_EQ(testing::Run("command -v parallel").exitCode, 0) << "GNU parallel is missing: sh .ci/deps installs it";
  const std::string bin = fs::path(PROBEBAKE_BINARY).parent_path().string();
  fs::create_directories(dir / "parallel");
  fs::create_directories(dir / "whole");
  const std::string merged = dir / "parallel/room.json", whole = dir / "whole/room.json";
  const std::string flags = "--rays 32 --points '-0.85,0.3,-1.32;0.5,2,0.3'";
  auto r = testing::Run("PATH=" + Quote(bin) + ":$PATH sh " + Quote(testing::SourcePath("examples/distributed/probes_parallel.sh")) + " " +
                        Quote(testing::SourcePath("examples/room.gltf")) + " " + Quote(testing::SourcePath("examples/room_bake.json")) + " " +
                        Quote(merged) + " 3 " + flags);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = RunProbebake("probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --bake " + Quote(testing::SourcePath("examples/room_bake.json")) +
                   " " + flags + " -q -o " + Quote(whole));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(testing::FileText(merged) == testing::FileText(whole));
  EXPECT_TRUE(testing::FileText(dir / "parallel/room.bin") == testing::FileText(dir / "whole/room.bin"));
  EXPECT_EQ(testing::FileText(dir / "whole/room.bin").size(), (120u + 2u) * 9 * 3 * 4);
}

}  // namespace
}  // namespace probebake
