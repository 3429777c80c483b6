// A batch split over processes as a scheduler runs it: `sh --shard K/N` in separate processes,
// then `merge`, must give the bytes of the one-process run; parts that are missing, repeated,
// foreign or cut short are errors naming them; `--shard auto` reads Slurm's and Kubernetes'
// environment.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/shard_runs.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunProbebake;
using testing::TempDir;

// Eleven maps of different content (a prime count, so no shard count divides it) and their list.
class ShardBatch : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream list(dir / "maps.txt");
    for (int k = 0; k < 11; ++k) {
      const std::string map = dir / ("map" + std::to_string(k) + ".exr");
      testing::WriteConstantExr(map, 16 + 8 * (k % 3), 8 + 4 * (k % 3), 0.25f + 0.5f * float(k));
      list << map << "\n";
    }
    list << testing::SourcePath("examples/courtyard.exr") << "\n";
  }

  // `sh @maps.txt ARGS`.
  std::string ShBatch(const std::string& args) const { return "sh @" + Quote(dir / "maps.txt") + " " + args; }

  TempDir dir;
};

TEST_F(ShardBatch, MergedShardsEqualTheOneProcessRun) {
  for (const std::string args : {"--json --coeffs 16 --window auto", "--convention unity"}) {
    const std::string whole = dir / "whole.out";
    const auto one = RunProbebake("sh @" + Quote(dir / "maps.txt") + " " + args + " -o " + Quote(whole));
    ASSERT_EQ(one.exitCode, 0) << one.err;
    ASSERT_FALSE(testing::FileText(whole).empty());
    for (int n : {1, 3, 7, 13}) {  // 13: more shards than maps, so one shard is empty
      const auto parts = testing::RunShards(ShBatch(args), n, dir, "n" + std::to_string(n));
      const std::string merged = dir / "merged.out";
      const auto m = RunProbebake("merge" + testing::JoinedPaths(parts) + " -o " + Quote(merged));
      ASSERT_EQ(m.exitCode, 0) << m.err;
      EXPECT_EQ(testing::FileText(merged), testing::FileText(whole)) << args << ", " << n << " shards";
    }
  }
}

TEST_F(ShardBatch, AShardRerunOrRunOnOneThreadWritesTheSameBytes) {
  const std::string a = dir / "a.part", b = dir / "b.part";
  const std::string run = "sh @" + Quote(dir / "maps.txt") + " --json --shard 1/3 -o ";
  ASSERT_EQ(RunProbebake(run + Quote(a)).exitCode, 0);
  ASSERT_EQ(RunProbebake(run + Quote(b) + " -j1").exitCode, 0);
  EXPECT_EQ(testing::FileText(a), testing::FileText(b));
}

TEST_F(ShardBatch, MissingRepeatedForeignAndShortPartsAreRefusedByName) {
  const auto parts = testing::RunShards(ShBatch("--json"), 3, dir, "p");
  std::vector<std::string> sorted = parts;
  std::sort(sorted.begin(), sorted.end());  // p.0, p.1, p.2

  auto r = RunProbebake("merge " + Quote(sorted[0]) + " " + Quote(sorted[2]));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("shard 1 of 3 missing"), std::string::npos) << r.err;

  r = RunProbebake("merge --missing " + Quote(sorted[0]) + " " + Quote(sorted[2]));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "1\n");

  const std::string copy = dir / "copy.part";
  fs::copy_file(sorted[1], copy);
  r = RunProbebake("merge" + testing::JoinedPaths(sorted) + " " + Quote(copy));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("are both shard 1 of 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(copy), std::string::npos) << r.err;

  // Another batch: other settings, the same list.
  const std::string foreign = dir / "foreign.part";
  ASSERT_EQ(RunProbebake("sh @" + Quote(dir / "maps.txt") + " --json --coeffs 4 --shard 1/3 -o " + Quote(foreign)).exitCode, 0);
  r = RunProbebake("merge " + Quote(sorted[0]) + " " + Quote(foreign) + " " + Quote(sorted[2]));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(foreign + "' belongs to another batch"), std::string::npos) << r.err;

  // A shard whose input failed: its part lacks the item, and merge says which and what to rerun.
  fs::remove(dir / "map4.exr");  // item 4, shard 1 of 3
  const std::string broken = dir / "broken.part";
  r = RunProbebake("sh @" + Quote(dir / "maps.txt") + " --json --shard 1/3 -o " + Quote(broken));
  EXPECT_EQ(r.exitCode, 1);
  r = RunProbebake("merge " + Quote(sorted[0]) + " " + Quote(broken) + " " + Quote(sorted[2]));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("lacks item 4 of shard 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rerun shard 1/3"), std::string::npos) << r.err;

  // Not a part file at all, and a part cut in the middle of a line.
  r = RunProbebake("merge " + Quote(dir / "maps.txt"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("maps.txt"), std::string::npos) << r.err;
  const std::string cut = dir / "cut.part";
  const std::string text = testing::FileText(sorted[1]);
  std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() - 20);
  r = RunProbebake("merge " + Quote(sorted[0]) + " " + Quote(cut) + " " + Quote(sorted[2]));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(cut + "' line"), std::string::npos) << r.err;
}

TEST_F(ShardBatch, AutoTakesTheShardFromSlurmOrKubernetes) {
  const std::string want = dir / "want.part", slurm = dir / "slurm.part", k8s = dir / "k8s.part";
  const std::string sh = Quote(PROBEBAKE_BINARY) + " sh @" + Quote(dir / "maps.txt") + " --json ";
  ASSERT_EQ(RunProbebake("sh @" + Quote(dir / "maps.txt") + " --json --shard 2/4 -o " + Quote(want)).exitCode, 0);
  // A Slurm array --array=1-4: task IDs start at 1.
  auto r = testing::Run("env SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=4 " + sh + "--shard auto -o " + Quote(slurm));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(testing::FileText(slurm), testing::FileText(want));
  r = testing::Run("env -u SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX=2 " + sh + "--shard auto/4 -o " + Quote(k8s));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(testing::FileText(k8s), testing::FileText(want));
  r = testing::Run("env -u SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX=2 " + sh + "--shard auto");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("auto/N"), std::string::npos) << r.err;
  r = testing::Run("env -u SLURM_ARRAY_TASK_ID -u JOB_COMPLETION_INDEX " + sh + "--shard auto");
  EXPECT_EQ(r.exitCode, 2);
}

// examples/distributed/sh_parallel.sh, as the README gives it: GNU parallel runs the shards.
TEST_F(ShardBatch, TheGnuParallelExampleGivesTheOneProcessResult) {
  ASSERT_EQ(testing::Run("command -v parallel").exitCode, 0) << "GNU parallel is missing: sh .ci/deps installs it";
  const std::string bin = fs::path(PROBEBAKE_BINARY).parent_path().string();
  const std::string merged = dir / "parallel.jsonl", whole = dir / "whole.jsonl";
  auto r = testing::Run("PATH=" + Quote(bin) + ":$PATH sh " + Quote(testing::SourcePath("examples/distributed/sh_parallel.sh")) + " " +
                        Quote(dir.Path().string()) + " " + Quote(merged) + " 5");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = testing::Run("find " + Quote(dir.Path().string()) + " -name '*.exr' | sort | " + Quote(PROBEBAKE_BINARY) + " sh - --json -q -o " +
                   Quote(whole));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string text = testing::FileText(merged);
  EXPECT_EQ(text, testing::FileText(whole));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 11);
}

TEST_F(ShardBatch, BadShardValuesAreUsageErrors) {
  for (const std::string bad : {"3/3", "-1/3", "1/0", "x", "1/", "/2", "1/2/3", "99999999999/2"}) {
    const auto r = RunProbebake("sh @" + Quote(dir / "maps.txt") + " --shard " + Quote(bad));
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace probebake
