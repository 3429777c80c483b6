// `probebake probes --adaptive` as a user runs it: the example room's adaptive set through the
// files, read back by the runtime library; the same bytes for -j1 and -j2; the report on stderr
// and in --json; and the flags it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <probebake/runtime/probe_file.h>

#include "test_support.h"

namespace probebake {
namespace {

using testing::Quote;
using testing::RunProbebake;
using testing::TempDir;

std::string RoomArgs() {
  // Cells of 1.7 × 2.4 × 2.2 m; a 0.5 m minimum spacing allows one level (0.57 m).
  return "probes " + Quote(testing::SourcePath("examples/room.gltf")) +
         " --grid -1.7,0.3,-2.2:1.7,2.7,2.2:3,2,3 --adaptive --error 0.1 --min-spacing 0.5 --rays 64";
}

TEST(CliAdaptiveProbes, TheRoomThroughTheFilesAndTheRuntime) {
  TempDir dir;
  const auto one = RunProbebake(RoomArgs() + " -j1 --json -o " + Quote(dir / "a.json"));
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const auto two = RunProbebake(RoomArgs() + " -j2 -o " + Quote(dir / "b.json"));
  ASSERT_EQ(two.exitCode, 0) << two.err;
  EXPECT_EQ(testing::FileText(dir / "a.bin"), testing::FileText(dir / "b.bin"));
  EXPECT_NE(two.err.find("adaptive: error target 0.1"), std::string::npos) << two.err;

  const auto report = nlohmann::json::parse(one.out);
  ASSERT_EQ(report["adaptive"].size(), 1u);
  const auto& a = report["adaptive"][0];
  EXPECT_EQ(a["max_level"], 1);
  EXPECT_EQ(a["bricks_at_level"][0].get<size_t>() + a["bricks_at_level"][1].get<size_t>(), 2u * 1u * 2u);
  EXPECT_LE(a["worst_test_error"].get<double>(), 0.1);
  EXPECT_GT(a["test_probes"].get<size_t>(), 0u);

  const auto file = nlohmann::json::parse(testing::FileText(dir / "a.json"));
  const auto& set = file["sets"][0];
  EXPECT_EQ(set["kind"], "adaptive");
  EXPECT_EQ(set["placement"]["error_target"], 0.1);
  EXPECT_EQ(set["placement"]["bricks_at_level"], a["bricks_at_level"]);
  EXPECT_EQ(set["count"], a["probes_stored"]);

  const runtime::ProbeFile read = runtime::ProbeFile::Read(dir / "a.json");
  ASSERT_EQ(read.Sets().size(), 1u);
  EXPECT_EQ(read.Sets()[0].kind, runtime::ProbeSetInfo::Kind::Adaptive);
  EXPECT_EQ(read.Sets()[0].count, set["count"].get<size_t>());
  // At a stored probe that is valid and inside its cell's block, the sample is that probe.
  const auto levels = set["cell_level"].get<std::vector<int>>();
  const auto firsts = set["cell_first"].get<std::vector<size_t>>();
  for (size_t c = 0; c < levels.size(); ++c) {
    if (levels[c] != 1) continue;
    const size_t probe = firsts[c] + 1 + 4 * (1 + 4 * 1);  // (1, 1, 1) of the 4 × 4 × 4 brick
    if (!read.Probes()[probe].valid) continue;
    const runtime::ShCoeffs got = read.Sample(0, read.Probes()[probe].position), want = read.Raw(probe);
    for (int i = 0; i < 9; ++i)
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got.c[i][ch], want.c[i][ch], 1e-5 * (1 + std::abs(want.c[i][ch])));
  }
}

TEST(CliAdaptiveProbes, RefusesWhatItCannotDo) {
  TempDir dir;
  const std::string room = "probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --rays 16 -o " + Quote(dir / "x.json");
  auto refused = [&](const std::string& flags, const std::string& words) {
    const auto r = RunProbebake(room + " " + flags);
    EXPECT_EQ(r.exitCode, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << flags << ": " << r.err;
  };
  refused("--grid -1,1,-1:1,2,1:2,2,2 --adaptive --shard 0/2", "does not split over shards");
  refused("--grid -1,1,-1:1,2,1:2,2,2 --error 0.1", "give one of them too");
  refused("--points 0,1,0 --adaptive", "needs a grid");
  refused("--grid -1,1,-1:1,1,1:2,1,2 --adaptive", "at least 2 probes along every axis");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
}

}  // namespace
}  // namespace probebake

namespace probebake {
namespace {

TEST(CliCoeffsAuto, TheFileSaysWhichCountAndWhy) {
  TempDir dir;
  const auto r = RunProbebake("probes " + Quote(testing::SourcePath("examples/room.gltf")) +
                              " --grid -1.7,0.3,-2.2:1.7,2.7,2.2:2,2,2 --rays 64 --coeffs auto --error 0.05 --json -o " + Quote(dir / "a.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("--coeffs auto:"), std::string::npos) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  const auto file = nlohmann::json::parse(testing::FileText(dir / "a.json"));
  const int coeffs = file["coeffs"];
  EXPECT_TRUE(coeffs == 4 || coeffs == 9 || coeffs == 16);
  EXPECT_EQ(report["coeffs"], coeffs);
  EXPECT_EQ(file["coeffs_auto"]["coeffs"], coeffs);
  EXPECT_EQ(file["coeffs_auto"]["error_target"], 0.05);
  ASSERT_EQ(file["coeffs_auto"]["sets"].size(), 1u);
  const double band2 = file["coeffs_auto"]["sets"][0]["band2_p95"], band3 = file["coeffs_auto"]["sets"][0]["band3_p95"];
  EXPECT_EQ(coeffs, band3 > 0.05 ? 16 : band2 > 0.05 ? 9 : 4);
  EXPECT_EQ(testing::FileText(dir / "a.bin").size(), size_t(8 * coeffs * 3 * 4));
  EXPECT_EQ(runtime::ProbeFile::Read(dir / "a.json").Coeffs(), coeffs);
  // A target no band reaches keeps 4.
  const auto loose = RunProbebake("probes " + Quote(testing::SourcePath("examples/room.gltf")) +
                                  " --grid -1.7,0.3,-2.2:1.7,2.7,2.2:2,2,2 --rays 64 --coeffs auto --error 9 -q -o " + Quote(dir / "b.json"));
  ASSERT_EQ(loose.exitCode, 0) << loose.err;
  EXPECT_EQ(nlohmann::json::parse(testing::FileText(dir / "b.json"))["coeffs"], 4);
  EXPECT_EQ(
      RunProbebake("probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --points 0,1,0 --coeffs 5 -o " + Quote(dir / "c.json")).exitCode,
      2);
}

TEST(CliCoeffsAuto, TheBakeDescriptionAsksForItToo) {
  TempDir dir;
  const std::string room = "probes " + Quote(testing::SourcePath("examples/room.gltf"));
  auto describe = [&](const std::string& name, const std::string& keys) {
    std::ofstream(dir / name) << R"({"probes": [{"grid": {"min": [-1.7, 0.3, -2.2], "max": [1.7, 2.7, 2.2], "counts": [2, 2, 2]}}], "rays": 64, )"
                              << keys << "}";
    return " --bake " + Quote(dir / name);
  };
  // "coeffs": "auto" with its own target: a target no band reaches keeps 4, and the file says why.
  const auto loose = RunProbebake(room + describe("loose.json", R"("coeffs": "auto", "coeffs_error": 9)") + " -o " + Quote(dir / "a.json"));
  ASSERT_EQ(loose.exitCode, 0) << loose.err;
  EXPECT_NE(loose.err.find("--coeffs auto: 4 coefficients for error 9"), std::string::npos) << loose.err;
  const auto a = nlohmann::json::parse(testing::FileText(dir / "a.json"));
  EXPECT_EQ(a["coeffs"], 4);
  EXPECT_EQ(a["coeffs_auto"]["error_target"], 9);
  // The default target (0.05) against a tight one: the tight one keeps at least as many.
  const auto tight = RunProbebake(room + describe("tight.json", R"("coeffs": "auto", "coeffs_error": 0.001)") + " -q -o " + Quote(dir / "b.json"));
  ASSERT_EQ(tight.exitCode, 0) << tight.err;
  const auto b = nlohmann::json::parse(testing::FileText(dir / "b.json"));
  EXPECT_EQ(b["coeffs_auto"]["error_target"], 0.001);
  EXPECT_GE(b["coeffs"].get<int>(), 4);
  const double band2 = b["coeffs_auto"]["sets"][0]["band2_p95"], band3 = b["coeffs_auto"]["sets"][0]["band3_p95"];
  EXPECT_EQ(b["coeffs"], band3 > 0.001 ? 16 : band2 > 0.001 ? 9 : 4);
  // The flags override the description: --coeffs 9 bakes 9, --error replaces coeffs_error.
  const auto nine = RunProbebake(room + describe("nine.json", R"("coeffs": "auto")") + " --coeffs 9 -q -o " + Quote(dir / "c.json"));
  ASSERT_EQ(nine.exitCode, 0) << nine.err;
  EXPECT_EQ(nlohmann::json::parse(testing::FileText(dir / "c.json"))["coeffs"], 9);
  EXPECT_FALSE(nlohmann::json::parse(testing::FileText(dir / "c.json")).contains("coeffs_auto"));
  const auto flagged =
      RunProbebake(room + describe("flagged.json", R"("coeffs": "auto", "coeffs_error": 0.001)") + " --error 9 -q -o " + Quote(dir / "d.json"));
  ASSERT_EQ(flagged.exitCode, 0) << flagged.err;
  EXPECT_EQ(nlohmann::json::parse(testing::FileText(dir / "d.json"))["coeffs_auto"]["error_target"], 9);
  // coeffs_error alone, or a bad target, is the description's error (exit 1, naming the key).
  for (const std::string& keys : {std::string(R"("coeffs_error": 0.1)"), std::string(R"("coeffs": "auto", "coeffs_error": 0)")}) {
    const auto bad = RunProbebake(room + describe("bad.json", keys) + " -o " + Quote(dir / "e.json"));
    EXPECT_EQ(bad.exitCode, 1) << keys << ": " << bad.err;
    EXPECT_NE(bad.err.find("coeffs_error"), std::string::npos) << keys << ": " << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "e.json"));
  }
}

}  // namespace
}  // namespace probebake
