// `probebake probes` as a user runs it: a glTF scene in, NAME.json and NAME.bin out, checked
// against closed forms; the same bytes for any -j; and every kind of bad scene and bad flag.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "bake/example_room.h"
#include "probebake/formats/exr_file.h"
#include "bake/gltf_writer.h"
#include "bake/scene_builders.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunProbebake;
using testing::TempDir;

std::vector<float> ReadBin(const std::string& path) {
  const std::string bytes = testing::FileText(path);
  std::vector<float> v(bytes.size() / 4);
  std::memcpy(v.data(), bytes.data(), v.size() * 4);
  return v;
}

std::string FurnaceScene(const TempDir& dir) {
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(s, {0.5, 0.5, 0.5}, {2, 2, 2}), true);
  std::string path = dir / "furnace.gltf";
  testing::WriteGltf(path, s);
  return path;
}

TEST(CliProbes, FurnaceThroughTheFiles) {
  // Emission 2, albedo 0.5, one bounce: radiance 2 + 0.5·2 = 3 everywhere, L_0 = 2√π · 3.
  TempDir dir;
  const std::string scene = FurnaceScene(dir), out = dir / "furnace.json";
  const auto r = RunProbebake("probes " + Quote(scene) + " --points \"0,0,0;0.5,0.2,-0.3\" --bounces 1 --rays 256 -o " + Quote(out) + " -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(testing::FileText(out));
  EXPECT_EQ(j["format"], "probebake-probes");
  EXPECT_EQ(j["format_version"], 1);
  EXPECT_EQ(j["probe_count"], 2);
  EXPECT_EQ(j["coeffs"], 9);
  EXPECT_EQ(j["binary"]["file"], "furnace.bin");
  EXPECT_EQ(j["sets"][0]["kind"], "points");
  EXPECT_EQ(j["probes"]["valid"][0], true);
  const std::vector<float> bin = ReadBin(dir / "furnace.bin");
  ASSERT_EQ(bin.size(), 2u * 9 * 3);
  for (int p = 0; p < 2; ++p) {
    // Probe p, coefficient 0, red; 256 rays of two estimators (bounce and emitter sampling) mixed.
    EXPECT_NEAR(bin[p * 27 + 0], 2 * std::sqrt(kPi) * 3, 0.03 * 2 * std::sqrt(kPi) * 3);
    for (int i = 1; i < 9; ++i) EXPECT_NEAR(bin[p * 27 + i * 3 + 1], 0.0, 0.03 * 2 * std::sqrt(kPi) * 3) << i;
  }
}

TEST(CliProbes, ExampleRoomBakeIsDeterministicAndFollowsTheDescription) {
  TempDir dir;
  const std::string room = testing::SourcePath("examples/room.gltf"), bake = testing::SourcePath("examples/room_bake.json");
  const std::string args = "probes " + Quote(room) + " --bake " + Quote(bake) + " --rays 128 -q";
  ASSERT_EQ(RunProbebake(args + " -j1 -o " + Quote(dir / "a.json")).exitCode, 0);
  const auto r = RunProbebake(args + " -j2 -o " + Quote(dir / "b.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(testing::FileText(dir / "a.bin"), testing::FileText(dir / "b.bin"));
  std::string a = testing::FileText(dir / "a.json"), b = testing::FileText(dir / "b.json");
  // The files name their own binary: the only difference allowed.
  for (std::string* s : {&a, &b}) {
    const size_t at = s->find("\"file\": \"");
    s->erase(at, s->find('"', at + 9) - at);
  }
  EXPECT_EQ(a, b);
  const auto j = nlohmann::json::parse(testing::FileText(dir / "a.json"));
  EXPECT_EQ(j["probe_count"], 5 * 4 * 6);
  EXPECT_EQ(j["sets"][0]["counts"], nlohmann::json::array({5, 4, 6}));
  EXPECT_EQ(j["settings"]["rays"], 128);  // the flag overrode the description
  EXPECT_EQ(j["settings"]["relocate"], true);
  // Probes inside the tall block (x ∈ [−1.2, −0.2], y < 1.6, z ∈ [−1.6, −0.6]) moved out.
  size_t relocated = 0;
  for (size_t k = 0; k < j["probes"]["relocated"].size(); ++k)
    if (j["probes"]["relocated"][k].get<bool>()) {
      ++relocated;
      EXPECT_TRUE(j["probes"]["valid"][k].get<bool>());
    }
  EXPECT_GT(relocated, 0u);
  // A different seed changes the bits.
  ASSERT_EQ(RunProbebake(args + " --seed 2 -o " + Quote(dir / "c.json")).exitCode, 0);
  EXPECT_NE(testing::FileText(dir / "a.bin"), testing::FileText(dir / "c.bin"));
}

float HalfToFloat(uint16_t h) {
  const uint32_t sign = (h >> 15) & 1, exp = (h >> 10) & 31, mant = h & 1023;
  const float v = exp == 0 ? std::ldexp(float(mant), -24) : std::ldexp(float(mant | 1024), int(exp) - 25);
  return sign ? -v : v;
}

TEST(CliProbes, Ktx2TexturesHoldTheGridCoefficients) {
  TempDir dir;
  const std::string out = dir / "room.json";
  const auto r = RunProbebake("probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --bake " +
                              Quote(testing::SourcePath("examples/room_bake.json")) + " --rays 64 --ktx2 -q -o " + Quote(out));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(testing::FileText(out));
  ASSERT_EQ(j["textures"].size(), 9u);
  const std::vector<float> bin = ReadBin(dir / "room.bin");
  for (int c : {0, 4, 8}) {
    const std::string tex = dir / ("room_room_sh" + std::to_string(c) + ".ktx2");
    EXPECT_EQ(j["textures"][c]["file"], fs::path(tex).filename().string());
    const auto check = testing::RunTexcheck("ktx2_check.mjs", tex);
    EXPECT_EQ(check.exitCode, 0) << check.out;
    // Level 0's bytes (offset at byte 80 of the file): texel (i, j, k) is probe (i, j, k) of the 5×4×6 grid.
    const std::string bytes = testing::FileText(tex);
    uint64_t offset;
    std::memcpy(&offset, bytes.data() + 80, 8);
    for (const auto& [i, jj, k] : {std::array<int, 3>{0, 0, 0}, {4, 3, 5}, {2, 1, 3}}) {
      const size_t probe = size_t(i) + 5 * (size_t(jj) + 4 * k);
      const size_t texel = offset + 8 * probe;  // slices k, rows j, texels i: the same order
      for (int ch = 0; ch < 3; ++ch) {
        uint16_t h;
        std::memcpy(&h, bytes.data() + texel + 2 * ch, 2);
        const float want = bin[probe * 27 + c * 3 + ch];
        EXPECT_NEAR(HalfToFloat(h), want, 1e-3 * std::abs(want) + 1e-4) << c << " " << probe << " " << ch;
      }
    }
  }
}

TEST(CliProbes, NoiseTargetChoosesTheRaysPerProbe) {
  // Each probe is baked with 64, 128, … rays until its noise estimate meets the target or the
  // rays reach the cap; the choice is deterministic like everything else.
  TempDir dir;
  const std::string args = "probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --bake " +
                           Quote(testing::SourcePath("examples/room_bake.json")) + " --rays 64 --noise-target 0.05 --max-rays 1024 -q";
  ASSERT_EQ(RunProbebake(args + " -j1 -o " + Quote(dir / "a.json")).exitCode, 0);
  ASSERT_EQ(RunProbebake(args + " -j2 -o " + Quote(dir / "b.json")).exitCode, 0);
  EXPECT_EQ(testing::FileText(dir / "a.bin"), testing::FileText(dir / "b.bin"));
  const auto j = nlohmann::json::parse(testing::FileText(dir / "a.json"));
  std::set<int> used;
  for (size_t k = 0; k < j["probes"]["rays"].size(); ++k) {
    const int rays = j["probes"]["rays"][k];
    used.insert(rays);
    EXPECT_TRUE(j["probes"]["noise"][k].get<double>() <= 0.05 || rays == 1024) << k;
    EXPECT_EQ(rays & (rays - 1), 0) << rays;  // 64 × a power of two
  }
  EXPECT_GT(used.size(), 1u);  // the room's probes are not all equally noisy
  EXPECT_EQ(j["settings"]["noise_target"], 0.05);
}

TEST(CliProbes, MissedNoiseTargetIsReported) {
  // A target the probes cannot reach by --max-rays: a warning with the count (every valid probe)
  // and the worst noise, the count in --json and in the probe file; a reachable one leaves both
  // at 0.
  TempDir dir;
  const std::string args = "probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --bake " +
                           Quote(testing::SourcePath("examples/room_bake.json")) + " --grid -1,1,-1:1,2,1:2,1,1 --rays 64 --max-rays 128 --json";
  const auto tight = RunProbebake(args + " --noise-target 0.0001 -o " + Quote(dir / "a.json"));
  ASSERT_EQ(tight.exitCode, 0) << tight.err;
  const auto report = nlohmann::json::parse(tight.out);
  const int probes = report["probes"], valid = probes - report["invalid"].get<int>();
  EXPECT_GT(valid, 100);  // the bake file's 120 and the two of --grid, most of them valid
  const std::string count = std::to_string(valid) + " of " + std::to_string(probes);
  EXPECT_NE(tight.err.find(count + " probes missed --noise-target 0.0001 at --max-rays 128 (worst noise "), std::string::npos) << tight.err;
  EXPECT_EQ(report["noise_target_missed"], valid);
  EXPECT_EQ(nlohmann::json::parse(testing::FileText(dir / "a.json"))["noise_target_missed"], valid);
  const auto loose = RunProbebake(args + " --noise-target 5 -o " + Quote(dir / "b.json"));
  ASSERT_EQ(loose.exitCode, 0) << loose.err;
  EXPECT_EQ(loose.err.find("missed"), std::string::npos) << loose.err;
  EXPECT_EQ(nlohmann::json::parse(loose.out)["noise_target_missed"], 0);
  EXPECT_EQ(nlohmann::json::parse(testing::FileText(dir / "b.json"))["noise_target_missed"], 0);
}

TEST(CliProbes, SquareSkyNeedsItsLayout) {
  TempDir dir;
  const std::string scene = FurnaceScene(dir), sky = dir / "ball.exr";
  testing::WriteConstantExr(sky, 64, 64, 2.0f);
  const std::string args = "probes " + Quote(scene) + " --points 0,0,0 --rays 16 --sky " + Quote(sky) + " -q -o " + Quote(dir / "p.json");
  const auto without = RunProbebake(args);
  EXPECT_EQ(without.exitCode, 1);
  EXPECT_NE(without.err.find("--from mirrorball|angular|octahedral"), std::string::npos) << without.err;
  EXPECT_EQ(RunProbebake(args + " --sky-from mirrorball").exitCode, 0);
  std::ofstream(dir / "bake.json") << R"({"environment": {"map": "ball.exr", "layout": "angular"}})";
  EXPECT_EQ(
      RunProbebake("probes " + Quote(scene) + " --points 0,0,0 --rays 16 --bake " + Quote(dir / "bake.json") + " -q -o " + Quote(dir / "q.json"))
          .exitCode,
      0);
}

TEST(CliProbes, StoresASmallMapPerProbe) {
  // The furnace (radiance 3 everywhere after one bounce) stored as 8×8 octahedral maps and as
  // 4² cubes: every stored texel is about 3, tiled as the JSON says.
  TempDir dir;
  const std::string scene = FurnaceScene(dir);
  for (const std::string layout : {"octahedral", "cube"}) {
    const std::string out = dir / (layout + ".json");
    const auto r = RunProbebake("probes " + Quote(scene) + " --points \"0,0,0;0.3,0,0;0,0.3,0\" --bounces 1 --rays 64 --store " + layout +
                                " --store-size " + (layout == "cube" ? "4" : "8") + " --store-samples 64 -q -o " + Quote(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(testing::FileText(out));
    EXPECT_EQ(j["maps"]["layout"], layout);
    const auto atlas = ReadExr(dir / (layout + "_maps.exr"));
    EXPECT_EQ(atlas.image.Width(), layout == "cube" ? 24 : 16);   // 6 faces × 4, or 2 columns × 8
    EXPECT_EQ(atlas.image.Height(), layout == "cube" ? 12 : 16);  // 3 probes × 4, or 2 rows × 8
    const int tiles = layout == "cube" ? 3 * 6 * 16 : 3 * 64;
    double sum = 0;
    int count = 0;
    for (int y = 0; y < atlas.image.Height(); ++y)
      for (int x = 0; x < atlas.image.Width(); ++x) {
        if (layout == "octahedral" && x >= 8 && y >= 8) continue;  // the empty fourth tile
        sum += atlas.image.Texel(x, y)[0];
        ++count;
      }
    EXPECT_EQ(count, tiles);
    EXPECT_NEAR(sum / count, 3.0, 0.05) << layout;
  }
}

TEST(CliProbes, CtrlCStopsWithNoOutput) {
  // A bake of many seconds, interrupted after half a second: exit by SIGINT, no file left.
  TempDir dir;
  const std::string out = dir / "p.json";
  const auto r = testing::Run("timeout -s INT 0.5 " + Quote(PROBEBAKE_BINARY) + " probes " + Quote(testing::SourcePath("examples/room.gltf")) +
                              " --bake " + Quote(testing::SourcePath("examples/room_bake.json")) + " --rays 500000 -q -o " + Quote(out));
  EXPECT_EQ(r.exitCode, 124) << r.err;  // timeout's status when it had to send the signal
  EXPECT_TRUE(fs::is_empty(dir.Path())) << "left: " << fs::directory_iterator(dir.Path())->path();
}

TEST(CliProbes, ConventionPresetsAndSixteenCoefficients) {
  TempDir dir;
  const std::string scene = FurnaceScene(dir);
  ASSERT_EQ(
      RunProbebake("probes " + Quote(scene) + " --points 0,0,0 --bounces 0 --rays 64 --coeffs 16 --convention godot -q -o " + Quote(dir / "g.json"))
          .exitCode,
      0);
  const std::vector<float> bin = ReadBin(dir / "g.bin");
  ASSERT_EQ(bin.size(), 16u * 3);
  EXPECT_NEAR(bin[0], 2 * std::sqrt(kPi) * 2 / kPi, 1e-5);  // godot stores L_i / π
  EXPECT_EQ(nlohmann::json::parse(testing::FileText(dir / "g.json"))["convention"], "godot");
}

TEST(CliProbes, BlackProbesAreCountedInAWarning) {
  // A closed box with no emission and the sky outside: the probe inside sees no light at all,
  // the one outside sees the sky.
  TempDir dir;
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(s, {0.5, 0.5, 0.5}), true);
  const std::string scene = dir / "dark.gltf";
  testing::WriteGltf(scene, s);
  const auto r = RunProbebake("probes " + Quote(scene) + " --points \"0,0,0;5,0,0\" --sky-color 1,1,1 --rays 16 -o " + Quote(dir / "p.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("1 of 2 probes of '" + scene + "' are exactly black (L0 = 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("): set 0 1;"), std::string::npos) << r.err;
  const auto lit = RunProbebake("probes " + Quote(scene) + " --points 5,0,0 --sky-color 1,1,1 --rays 16 -o " + Quote(dir / "q.json"));
  ASSERT_EQ(lit.exitCode, 0) << lit.err;
  EXPECT_EQ(lit.err.find("exactly black"), std::string::npos) << lit.err;
}

// Found by going through every flag of `probes` and `info` with 0, negative, NaN, huge and
// wrong-type values (issue 12): these were taken as "not given", or answered with a page of digits.
TEST(CliProbes, FlagsThatFellBackToDefaultsOrRambledAreRefusedInOneLine) {
  TempDir dir;
  const std::string scene = FurnaceScene(dir), out = dir / "p.json";
  const std::string probes = "probes " + Quote(scene) + " --points 0,0,0 --rays 16 -o " + Quote(out) + " ";
  struct Case {
    std::string args, expect;
  };
  for (const Case& c :
       {Case{probes + "--exclude ''", "--exclude '': an empty name"}, Case{probes + "--max-triangles 0", "--max-triangles: 0 must be between 1 and"},
        Case{probes + "--max-pixels 0", "--max-pixels: 0 must be between 1 and"},
        Case{probes + "--max-triangles -5", "--max-triangles: -5 must be between 1 and"},
        Case{"info " + Quote(scene) + " --from mirrorball", "--from describes an image; '" + scene + "' is a glTF scene"},
        Case{"info " + Quote(scene) + " --colorspace sRGB", "--colorspace describes an image"},
        Case{"info " + Quote(testing::SourcePath("examples/courtyard.exr")) + " --scene 1", "--scene chooses among a glTF file's scenes"}}) {
    const auto r = RunProbebake(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << ": " << r.err;
    EXPECT_LT(r.err.size(), 300u) << c.args << ": one line: " << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
  // The description's coeffs: 10 is neither 9 nor 16, whatever range it falls in.
  std::ofstream(dir / "coeffs.json") << R"({"probes": [{"points": [[0, 0, 0]]}], "coeffs": 10})";
  const auto r = RunProbebake("probes " + Quote(scene) + " --bake " + Quote(dir / "coeffs.json") + " -o " + Quote(out));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("coeffs: must be 9, 16 or \"auto\""), std::string::npos) << r.err;
}

TEST(CliProbes, BadScenesAndFlags) {
  TempDir dir;
  const std::string scene = FurnaceScene(dir);
  Scene empty;
  testing::AddMaterial(empty, {1, 1, 1});
  std::ofstream(dir / "empty.gltf") << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})";
  std::string broken = testing::GltfText(testing::ExampleRoom());
  broken.erase(broken.find("base64,") + 7, 100);
  std::ofstream(dir / "broken.gltf") << broken;
  std::ofstream(dir / "typo.json") << R"({"probes": [{"points": [[0, 0, 0]]}], "rayz": 10})";
  std::ofstream(dir / "badscene.json") << R"({"probes": [{"points": [[0, 0, 0]]}], "scene": -1})";
  std::ofstream(dir / "badgrid.json") << R"({"probes": [{"grid": {"min": [0, 0, 0], "max": [1, 1, 1]}}]})";
  struct Case {
    std::string args, expect;
    int exitCode;
  };
  const std::string out = dir / "p.json";
  const Case cases[] = {
      {"probes " + Quote(dir / "nope.gltf") + " --points 0,0,0 -o " + Quote(out), "nope.gltf': no such file", 1},
      {"probes " + Quote(dir / "empty.gltf") + " --points 0,0,0 -o " + Quote(out), "empty.gltf': the scene has no triangles", 1},
      {"probes " + Quote(dir / "broken.gltf") + " --points 0,0,0 -o " + Quote(out), "broken.gltf'", 1},
      {"probes " + Quote(scene) + " -o " + Quote(out), "no probes to bake", 2},
      {"probes " + Quote(scene) + " --points 0,0 -o " + Quote(out), "a point has 3 coordinates", 2},
      {"probes " + Quote(scene) + " --grid 0,0,0:1,1,1 -o " + Quote(out), "give counts (MIN:MAX:COUNTS) or --spacing", 2},
      {"probes " + Quote(scene) + " --points 0,0,0 -o " + Quote(dir / "p.txt"), "must end in .json", 2},
      {"probes " + Quote(scene) + " --points 0,0,0 -o " + Quote(dir / "nodir/p.json"), "nodir/p.json': folder '", 1},
      {"probes " + Quote(scene) + " --bake " + Quote(dir / "typo.json") + " -o " + Quote(out), "typo.json': top level: unknown key 'rayz'", 1},
      {"probes " + Quote(scene) + " --bake " + Quote(dir / "badgrid.json") + " -o " + Quote(out), "needs exactly one of 'counts' and 'spacing'", 1},
      {"probes " + Quote(scene) + " --grid 0,0,0:1,1,1:100000,100000,1000 -o " + Quote(out), "probes need about", 1},
      {"probes " + Quote(scene) + " --points 0,0,0 --coeffs 4 -o " + Quote(out), "--coeffs 4: must be 9, 16 or auto", 2},
      {"probes " + Quote(scene) + " --points 0,0,0 --sky " + Quote(dir / "nosky.exr") + " -o " + Quote(out), "nosky.exr': no such file", 1},
      {"probes " + Quote(scene) + " --points 0,0,0 --scene hall -o " + Quote(out), "no scene 'hall' (its scenes: 0)", 2},
      {"probes " + Quote(scene) + " --bake " + Quote(dir / "badscene.json") + " -o " + Quote(out),
       "scene: must be a scene's index (0, 1, ...) or its name", 1},
  };
  for (const Case& c : cases) {
    const auto r = RunProbebake(c.args);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find("probebake probes: error:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(dir / "p.bin"));
  }
  // Probes outside every surface: a warning, and the bake goes on.
  const auto far = RunProbebake("probes " + Quote(scene) + " --points 50,0,0 --rays 16 -o " + Quote(out));
  EXPECT_EQ(far.exitCode, 0) << far.err;
  EXPECT_NE(far.err.find("lies outside the bounds of every surface"), std::string::npos) << far.err;
}

}  // namespace
}  // namespace probebake
