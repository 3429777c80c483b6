// `probebake sh` as a user runs it: one file, batches from arguments, lists and stdin, a broken
// file among good ones, presets, rotation, reconstruction, and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "probebake/formats/env_map_file.h"
#include "probebake/formats/exr_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/sh/convention.h"
#include "probebake/sh/projection.h"
#include "probebake/sh/rotation.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunProbebake;
using testing::TempDir;
using testing::WriteConstantExr;

const std::string kShExample = testing::SourcePath("examples/courtyard.exr");

std::vector<nlohmann::json> JsonLines(const std::string& out) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

ShCoeffs LibraryProjection(const std::string& file, int coeffs) {
  LoadedEnvMap m = ReadEnvMap(file, {});
  for (Image& face : m.map.faces) ReplaceBadTexels(face);
  return ProjectEnvMap(m.map, coeffs);
}

TEST(CliSh, OneFileAsJsonEqualsTheLibrary) {
  const auto r = RunProbebake("sh " + Quote(kShExample) + " --json --coeffs 16");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto lines = JsonLines(r.out);
  ASSERT_EQ(lines.size(), 1u);
  const nlohmann::json& j = lines[0];
  EXPECT_EQ(j["file"], kShExample);
  EXPECT_EQ(j["coeffs"], 16);
  EXPECT_EQ(j["convention"], "raw");
  EXPECT_EQ(j["window"], "none");
  ASSERT_EQ(j["sh"].size(), 16u);
  const ShCoeffs want = LibraryProjection(kShExample, 16);
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(j["sh"][i][c].get<double>(), want.c[i][c]) << i;
}

TEST(CliSh, ConstantMapGivesTwoRootPi) {
  TempDir dir;
  const std::string file = dir / "grey.exr";
  WriteConstantExr(file, 128, 64, 0.5f);
  const auto r = RunProbebake("sh " + Quote(file) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = JsonLines(r.out).at(0);
  // The weights sum to 4π exactly; the other coefficients carry the quadrature's O(h⁴) error.
  EXPECT_NEAR(j["sh"][0][1].get<double>(), 2 * std::sqrt(kPi) * 0.5, 1e-12);
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(j["sh"][i][1].get<double>(), 0.0, 1e-5) << i;
}

TEST(CliSh, BatchWithABrokenFileReportsItAndGoesOn) {
  TempDir dir;
  const std::string broken = dir / "broken.exr", grey = dir / "grey.exr";
  WriteConstantExr(broken, 64, 32, 1.0f);
  fs::resize_file(broken, fs::file_size(broken) / 2);
  WriteConstantExr(grey, 64, 32, 2.0f);
  std::ofstream(dir / "list.txt") << "# maps\n" << kShExample << "\n\n" << broken << "\n";
  const auto r = RunProbebake("sh @" + Quote(dir / "list.txt") + " " + Quote(grey) + " --json -j2");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("probebake sh: error: cannot read '" + broken + "'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 files failed"), std::string::npos) << r.err;
  const auto lines = JsonLines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  EXPECT_EQ(lines[0]["file"], kShExample);  // input order
  EXPECT_EQ(lines[1]["file"], grey);
  // The same list on stdin.
  const auto s = testing::Run("printf '%s\\n' " + Quote(kShExample) + " " + Quote(grey) + " | " + Quote(PROBEBAKE_BINARY) + " sh - --json");
  EXPECT_EQ(s.exitCode, 0) << s.err;
  EXPECT_EQ(JsonLines(s.out).size(), 2u);
}

TEST(CliSh, SameOutputForAnyThreadCountAndToAFile) {
  TempDir dir;
  const std::string grey = dir / "grey.exr";
  WriteConstantExr(grey, 64, 32, 2.0f);
  const std::string args = "sh " + Quote(kShExample) + " " + Quote(grey) + " " + Quote(kShExample) + " --coeffs 16 --window auto --json";
  const auto a = RunProbebake(args + " -j1"), b = RunProbebake(args + " -j2");
  ASSERT_EQ(a.exitCode, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const std::string out = dir / "sh.jsonl";
  ASSERT_EQ(RunProbebake(args + " -o " + Quote(out)).exitCode, 0);
  std::ifstream in(out);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), a.out);
}

TEST(CliSh, PresetsRotationIrradianceAndWindows) {
  const ShCoeffs raw = LibraryProjection(kShExample, 9);
  auto run = [](const std::string& flags) {
    const auto r = RunProbebake("sh " + Quote(kShExample) + " --json " + flags);
    EXPECT_EQ(r.exitCode, 0) << flags << r.err;
    return JsonLines(r.out).at(0);
  };
  for (ShConvention c :
       {ShConvention::Three, ShConvention::Filament, ShConvention::Unity, ShConvention::Godot, ShConvention::Babylon, ShConvention::ExtIbl}) {
    const auto j = run(std::string("--convention ") + ShConventionName(c));
    const ShCoeffs want = ToConvention(raw, c);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(j["sh"][i][0].get<double>(), want.c[i][0], 1e-12) << ShConventionName(c) << i;
    if (c == ShConvention::Unity) {
      EXPECT_EQ(j["unity_packed"]["unity_SHAr"].size(), 4u);
    }
  }
  const auto rotated = run("--rotate 90,10,-20");
  const ShCoeffs want = RotateSh(raw, RotationFromYawPitchRoll(90, 10, -20));
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(rotated["sh"][i][2].get<double>(), want.c[i][2], 1e-12) << i;
  const auto irr = run("--irradiance");
  const ShCoeffs e = RadianceToIrradiance(raw);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(irr["sh"][i][1].get<double>(), e.c[i][1], 1e-12) << i;
  const auto none = run(""), autoWindow = run("--window auto");
  EXPECT_LT(none["minimum"].get<double>(), 0.0);  // the courtyard's 9 coefficients ring
  EXPECT_GE(autoWindow["minimum"].get<double>(), 0.0);
  EXPECT_GT(autoWindow["peak_kept"].get<double>(), 0.3);
  EXPECT_LT(autoWindow["peak_kept"].get<double>(), 1.0);
}

TEST(CliSh, ReconstructionIsWrittenForEachInput) {
  TempDir dir;
  const std::string grey = dir / "grey.exr";
  WriteConstantExr(grey, 64, 32, 2.0f);
  const auto r = RunProbebake("sh " + Quote(kShExample) + " " + Quote(grey) + " -q --reconstruct " + Quote(dir / "{}_sh.exr"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "courtyard_sh.exr"));
  ASSERT_TRUE(fs::exists(dir / "grey_sh.exr"));
  // A constant map reconstructs to itself.
  const auto info = RunProbebake("info " + Quote(dir / "grey_sh.exr") + " --json");
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["width"], 512);
  EXPECT_NEAR(j["luminance"]["min"].get<double>(), 2.0, 2e-3);
  EXPECT_NEAR(j["luminance"]["max"].get<double>(), 2.0, 2e-3);
  const auto cube = RunProbebake("sh " + Quote(grey) + " -q --reconstruct " + Quote(dir / "grey.ktx2") + " --reconstruct-size 16");
  ASSERT_EQ(cube.exitCode, 0) << cube.err;
  EXPECT_EQ(testing::RunTexcheck("ktx2_check.mjs", dir / "grey.ktx2").exitCode, 0);
}

TEST(CliSh, BadInput) {
  TempDir dir;
  struct Case {
    std::string args, expect;
    int exitCode;
  };
  const std::string square = dir / "square.exr", tiny = dir / "tiny.exr", nan = dir / "nan.exr", unknown = dir / "sky.xyz", huge = dir / "huge.exr";
  testing::WriteExrClaimingSize(huge, 200000, 100000);
  WriteConstantExr(square, 32, 32, 1.0f);
  WriteConstantExr(tiny, 1, 1, 1.0f);
  Image im(64, 32);
  im.Texel(1, 1)[0] = NAN;
  ImageWriteOptions o;
  o.exrPixelType = ExrPixelType::Float;
  WriteExr(nan, im, o);
  std::ofstream(unknown) << "x";
  const Case cases[] = {
      {"sh " + Quote(dir / "missing.exr"), "missing.exr': no such file", 1},
      {"sh " + Quote(huge), "huge.exr': the 200000x100000 image decodes to 20,000,000,000 texels, more than the limit", 1},
      {"sh " + Quote(kShExample) + " -o /proc/probebake-sh.txt", "cannot write '/proc/probebake-sh.txt'", 1},
      {"sh " + Quote(unknown), "sky.xyz': unknown extension", 1},
      {"sh " + Quote(square), "--from mirrorball|angular|octahedral", 1},
      {"sh " + Quote(tiny), "tiny.exr': a 1x1 image is too small", 1},
      {"sh " + Quote(nan) + " --nan fail", "nan.exr' has 1 NaN and 0 Inf texels (--nan fail)", 1},
      {"sh @" + Quote(dir / "nolist.txt"), "cannot read the list '" + dir / "nolist.txt" + "'", 1},
      {"sh " + Quote(kShExample) + " -o " + Quote(dir / "nope/sh.txt"), "nope/sh.txt': folder '", 1},
      {"sh " + Quote(kShExample) + " " + Quote(kShExample) + " --reconstruct " + Quote(dir / "r.exr"), "needs {}", 2},
      {"sh " + Quote(kShExample) + " --coeffs 5", "--coeffs 5: must be 4, 9 or 16", 2},
      {"sh " + Quote(kShExample) + " --window box", "--window box: unknown", 2},
      {"sh " + Quote(kShExample) + " --convention unreal", "--convention unreal: unknown (known: raw, three", 2},
      {"sh " + Quote(kShExample) + " --rotate 1,x", "'x' is not a number of degrees", 2},
  };
  for (const Case& c : cases) {
    const auto r = RunProbebake(c.args);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find("probebake sh: error:"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "r.exr"));
  // The NaN file goes through by default, with a warning.
  const auto r = RunProbebake("sh " + Quote(nan) + " --json");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.err.find("1 NaN and 0 Inf texels; set to 0"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace probebake
