// The probebake binary as a user runs it: help and exit codes, conversions checked with the
// independent readers, and every kind of bad input named in the issue.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "probebake/formats/exr_file.h"
#include "probebake/formats/ktx2.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunProbebake;
using testing::RunTexcheck;
using testing::SourcePath;
using testing::TempDir;
using testing::WriteConstantExr;

const std::string kExample = SourcePath("examples/courtyard.exr");

// Nothing under the output name, and no temporary left beside it.
void ExpectNoOutput(const TempDir& dir, const std::string& output) {
  EXPECT_FALSE(fs::exists(output)) << output;
  for (const auto& e : fs::directory_iterator(dir.Path()))
    EXPECT_EQ(e.path().filename().string().find(".probebake-"), std::string::npos) << "temporary left: " << e.path();
}

TEST(Cli, HelpVersionAndExitCodes) {
  EXPECT_EQ(RunProbebake("--help").exitCode, 0);
  EXPECT_EQ(RunProbebake("").exitCode, 0);
  const auto v = RunProbebake("--version");
  EXPECT_EQ(v.exitCode, 0);
  EXPECT_NE(v.out.find("probebake 0."), std::string::npos) << v.out;
  for (const char* cmd : {"convert", "info", "sh", "probes", "prefilter", "capture"}) {
    const auto a = RunProbebake(std::string(cmd) + " --help");
    const auto b = RunProbebake(std::string("help ") + cmd);
    EXPECT_EQ(a.exitCode, 0) << cmd;
    EXPECT_EQ(b.exitCode, 0) << cmd;
    EXPECT_EQ(a.out, b.out) << cmd;
    EXPECT_NE(a.out.find("--threads"), std::string::npos) << a.out;
  }
  EXPECT_EQ(RunProbebake("help nonsense").exitCode, 2);
  EXPECT_EQ(RunProbebake("nonsense").exitCode, 2);
  const auto bad = RunProbebake("convert " + Quote(kExample) + " -o x.ktx2 --bogus");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("probebake convert: error:"), std::string::npos) << bad.err;
  EXPECT_EQ(RunProbebake("convert " + Quote(kExample)).exitCode, 2);  // -o missing
}

// Every long option printed by `probebake CMD --help` appears in man/probebake-CMD.1.scd, and
// every option the page documents exists.
TEST(Cli, ManPagesMatchHelp) {
  const std::regex helpOption(R"((?:^|[ ,])(--[a-z][a-z0-9-]*))");
  const std::regex pageOption(R"(\*(?:-[a-z], )?(--[a-z][a-z0-9-]*)\*)");
  for (const char* cmd : {"convert", "info", "sh", "probes", "prefilter", "capture"}) {
    const std::string help = RunProbebake(std::string(cmd) + " --help").out;
    std::set<std::string> fromHelp, fromPage;
    for (std::sregex_iterator it(help.begin(), help.end(), helpOption), end; it != end; ++it) fromHelp.insert((*it)[1]);
    fromHelp.erase("--help");
    std::ifstream in(SourcePath(std::string("man/probebake-") + cmd + ".1.scd"));
    ASSERT_TRUE(in) << "no man page for " << cmd;
    const std::string page((std::istreambuf_iterator<char>(in)), {});
    for (std::sregex_iterator it(page.begin(), page.end(), pageOption), end; it != end; ++it) fromPage.insert((*it)[1]);
    EXPECT_EQ(fromHelp, fromPage) << cmd;
  }
}

TEST(Cli, ConvertsTheExampleToACubeThatTheIndependentReaderAccepts) {
  TempDir dir;
  const std::string out = dir / "sky.ktx2";
  const auto r = RunProbebake("convert " + Quote(kExample) + " -o " + Quote(out) + " --size 64 --mips 0 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"output_layout\":\"cube\""), std::string::npos) << r.out;
  const auto check = RunTexcheck("ktx2_check.mjs", out);
  EXPECT_EQ(check.exitCode, 0) << check.out;
  const auto info = RunProbebake("info " + Quote(out));
  EXPECT_EQ(info.exitCode, 0);
  EXPECT_NE(info.out.find("levels:      7"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("layout:      cube"), std::string::npos) << info.out;
}

TEST(Cli, EveryLayoutRoundTripsThroughTheBinary) {
  // lat-long → each layout → lat-long, through files, recognised back without --from where the
  // layout can be recognised. The result must stay close to the input (relative mean luminance).
  TempDir dir;
  const auto info0 = RunProbebake("info --json " + Quote(kExample));
  ASSERT_EQ(info0.exitCode, 0);
  const auto mean = [](const std::string& json) {
    const auto at = json.find("\"mean\":");
    return std::stod(json.substr(at + 7));
  };
  const double m0 = mean(info0.out);
  struct Case {
    const char* to;
    const char* ext;
    const char* from;
  };
  for (const Case& c : {Case{"cube", "ktx2", ""}, Case{"cube", "dds", ""}, Case{"hcross", "exr", ""}, Case{"vcross", "exr", ""},
                        Case{"hstrip", "exr", ""}, Case{"vstrip", "exr", ""}, Case{"faces", "exr", ""}, Case{"mirrorball", "exr", "mirrorball"},
                        Case{"angular", "exr", "angular"}, Case{"octahedral", "exr", "octahedral"}, Case{"latlong", "hdr", ""}}) {
    const std::string mid = dir / (std::string("mid_") + c.to + "." + c.ext);
    const std::string back = dir / (std::string("back_") + c.to + ".exr");
    auto r = RunProbebake("convert " + Quote(kExample) + " -o " + Quote(mid) + " --to " + c.to + " --size 128 -q");
    ASSERT_EQ(r.exitCode, 0) << c.to << ": " << r.err;
    r = RunProbebake("convert " + Quote(mid) + " -o " + Quote(back) + " --to latlong -q" +
                     (*c.from ? std::string(" --from ") + c.from : std::string()));
    ASSERT_EQ(r.exitCode, 0) << c.to << ": " << r.err;
    const auto info = RunProbebake("info --json " + Quote(back));
    EXPECT_NEAR(mean(info.out) / m0, 1.0, 0.01) << c.to;
  }
}

TEST(Cli, PngOutputIsSrgbWithAlphaOutsideTheDisc) {
  TempDir dir;
  const std::string png = dir / "ball.png";
  ASSERT_EQ(RunProbebake("convert " + Quote(kExample) + " --to mirrorball --size 64 -o " + Quote(png)).exitCode, 0);
  const auto info = RunProbebake("info --json --from mirrorball " + Quote(png));
  EXPECT_NE(info.out.find("\"channels\":4"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("\"colorspace\":\"sRGB\""), std::string::npos) << info.out;
}

// ---- Bad input: one line naming the file and the problem, non-zero exit, no output ----------

struct BadCase {
  std::string args, expect;
  int exitCode;
};

void ExpectFailure(const TempDir& dir, const std::string& output, const BadCase& c) {
  const auto r = RunProbebake(c.args);
  EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
  EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\nstderr: " << r.err;
  EXPECT_NE(r.err.find("probebake convert: error:"), std::string::npos) << r.err;
  ExpectNoOutput(dir, output);
}

TEST(CliBadInput, UnreadableTruncatedAndUnknownFiles) {
  TempDir dir;
  const std::string out = dir / "out.ktx2";
  ExpectFailure(dir, out, {"convert " + Quote(dir / "missing.exr") + " -o " + Quote(out), "missing.exr': no such file", 1});
  const std::string truncated = dir / "truncated.exr";
  WriteConstantExr(truncated, 64, 32, 1.0f);
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  ExpectFailure(dir, out, {"convert " + Quote(truncated) + " -o " + Quote(out), "truncated.exr'", 1});
  const std::string garbage = dir / "garbage.exr";
  std::ofstream(garbage) << "this is not an image";
  ExpectFailure(dir, out, {"convert " + Quote(garbage) + " -o " + Quote(out), "garbage.exr'", 1});
  const std::string unknown = dir / "sky.xyz";
  std::ofstream(unknown) << "x";
  ExpectFailure(dir, out, {"convert " + Quote(unknown) + " -o " + Quote(out), "sky.xyz': unknown extension", 1});
  ExpectFailure(dir, dir / "out.foo",
                {"convert " + Quote(kExample) + " -o " + Quote(dir / "out.foo"), "out.foo': unknown extension (known: .exr", 2});
  const std::string badKtx = dir / "bad.ktx2";
  std::ofstream(badKtx) << std::string(100, 'k');
  ExpectFailure(dir, out, {"convert " + Quote(badKtx) + " -o " + Quote(out), "bad.ktx2': not a KTX2 file", 1});
}

TEST(CliBadInput, LayoutsThatCannotBeRecognised) {
  TempDir dir;
  const std::string out = dir / "out.ktx2";
  const std::string square = dir / "square.exr", wide = dir / "wide.exr", tiny = dir / "tiny.exr";
  WriteConstantExr(square, 32, 32, 1.0f);
  WriteConstantExr(wide, 96, 32, 1.0f);
  WriteConstantExr(tiny, 1, 1, 1.0f);
  ExpectFailure(dir, out, {"convert " + Quote(square) + " -o " + Quote(out), "--from mirrorball|angular|octahedral", 1});
  ExpectFailure(dir, out, {"convert " + Quote(wide) + " -o " + Quote(out), "wide.exr': cannot recognise the layout of a 96x32", 1});
  ExpectFailure(dir, out, {"convert " + Quote(tiny) + " -o " + Quote(out), "tiny.exr': a 1x1 image is too small", 1});
  ExpectFailure(dir, out, {"convert " + Quote(wide) + " --from hcross -o " + Quote(out), "is not a hcross", 1});
  // With --from the square one converts.
  EXPECT_EQ(RunProbebake("convert " + Quote(square) + " --from angular -o " + Quote(out) + " -q").exitCode, 0);
}

TEST(CliBadInput, NanInfAndNegativeTexels) {
  TempDir dir;
  const std::string out = dir / "out.exr";
  const std::string nan = dir / "nan.exr";
  Image im(64, 32);
  for (size_t t = 0; t < im.TexelCount(); ++t) im.Data()[4 * t] = im.Data()[4 * t + 1] = im.Data()[4 * t + 2] = 1.0f;
  im.Texel(3, 3)[0] = NAN;
  im.Texel(4, 3)[1] = INFINITY;
  im.Texel(5, 3)[2] = -INFINITY;
  im.Texel(6, 3)[0] = -2.0f;
  ImageWriteOptions o;
  o.exrPixelType = ExrPixelType::Float;
  WriteExr(nan, im, o);
  // Default: NaN/Inf zeroed, negatives kept, with warnings that count them, and the conversion goes on.
  const auto r = RunProbebake("convert " + Quote(nan) + " -o " + Quote(out) + " --json");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("1 NaN and 2 Inf texels; set to 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 texels with negative values; kept"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"nan\":1"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out));
  const auto info = RunProbebake("info " + Quote(out));
  EXPECT_NE(info.out.find("nan:         0"), std::string::npos) << info.out;
  fs::remove(out);
  ExpectFailure(dir, out, {"convert " + Quote(nan) + " -o " + Quote(out) + " --nan fail", "nan.exr' has 1 NaN and 2 Inf texels (--nan fail)", 1});
  const auto i = RunProbebake("info " + Quote(nan));
  EXPECT_NE(i.out.find("nan:         1"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("inf:         2"), std::string::npos) << i.out;
}

TEST(Cli, ConvertKeepsNegativeTexelsUnlessAskedOtherwise) {
  // A linear resampling must not alter data: a 2×2 block of R = −3 survives a same-size
  // conversion texel for texel and a halving as one texel of −3, with a warning that counts them.
  TempDir dir;
  const std::string in = dir / "negative.exr", same = dir / "same.exr", half = dir / "half.exr";
  Image im(64, 32);
  for (size_t t = 0; t < im.TexelCount(); ++t)
    for (int c = 0; c < 3; ++c) im.Data()[4 * t + c] = 0.25f * float(t % 7) + 0.5f;
  for (int y : {2, 3})
    for (int x : {6, 7}) im.Texel(x, y)[0] = -3.0f;
  ImageWriteOptions o;
  o.exrPixelType = ExrPixelType::Float;
  WriteExr(in, im, o);
  const auto r = RunProbebake("convert " + Quote(in) + " -o " + Quote(same) + " --format float");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("has 4 texels with negative values; kept"), std::string::npos) << r.err;
  const Image kept = ReadExr(same).image;
  ASSERT_EQ(kept.Width(), 64);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(kept.Texel(x, y)[c], im.Texel(x, y)[c], 1e-5) << x << ", " << y;
  ASSERT_EQ(RunProbebake("convert " + Quote(in) + " -o " + Quote(half) + " --size 16 --format float -q").exitCode, 0);
  EXPECT_NEAR(ReadExr(half).image.Texel(3, 1)[0], -3.0f, 1e-5);
  // --negative zero clamps them, --negative fail refuses the file.
  const auto z = RunProbebake("convert " + Quote(in) + " -o " + Quote(same) + " --format float --negative zero");
  ASSERT_EQ(z.exitCode, 0) << z.err;
  EXPECT_NE(z.err.find("clamped to 0"), std::string::npos) << z.err;
  EXPECT_EQ(ReadExr(same).image.Texel(6, 3)[0], 0.0f);
  EXPECT_NEAR(ReadExr(same).image.Texel(8, 3)[0], im.Texel(8, 3)[0], 1e-5);
  fs::remove(same);
  ExpectFailure(
      dir, same,
      {"convert " + Quote(in) + " -o " + Quote(same) + " --negative fail", "negative.exr' has 4 texels with negative values (--negative fail)", 1});
  ExpectFailure(dir, same, {"convert " + Quote(in) + " -o " + Quote(same) + " --negative maybe", "--negative maybe: must be keep, zero or fail", 2});
  ExpectFailure(dir, same, {"convert " + Quote(in) + " -o " + Quote(same) + " --quality best", "--quality best: must be exact or fast", 2});
  // --quality fast writes a map as well (its accuracy: ResampleFast.*); the energy drift it reports is not rounding.
  const auto fast = RunProbebake("convert " + Quote(in) + " -o " + Quote(same) + " --size 16 --format float --quality fast --json");
  ASSERT_EQ(fast.exitCode, 0) << fast.err;
  EXPECT_NE(fast.out.find("energy_drift"), std::string::npos) << fast.out;
  EXPECT_EQ(ReadExr(same).image.Width(), 32);
  fs::remove(same);
  // The radiance filters clamp, and say so.
  const auto sh = RunProbebake("sh " + Quote(in));
  EXPECT_EQ(sh.exitCode, 0) << sh.err;
  EXPECT_NE(sh.err.find("has 4 texels with negative values; clamped to 0: radiance cannot be negative"), std::string::npos) << sh.err;
}

TEST(CliBadInput, ImageTooLargeForMemoryIsRefusedBeforeAllocating) {
  TempDir dir;
  const std::string out = dir / "out.ktx2";
  // A valid EXR whose dataWindow then claims 200000 × 100000 texels (320 GB decoded).
  const std::string huge = dir / "huge.exr";
  testing::WriteExrClaimingSize(huge, 200000, 100000);
  ExpectFailure(dir, out,
                {"convert " + Quote(huge) + " -o " + Quote(out),
                 "huge.exr': the 200000x100000 image decodes to 20,000,000,000 texels, more than the limit", 1});
}

TEST(CliBadInput, OutputFolderMissingOrNotWritable) {
  TempDir dir;
  ExpectFailure(dir, dir / "nope/out.ktx2", {"convert " + Quote(kExample) + " -o " + Quote(dir / "nope/out.ktx2"), "nope/out.ktx2': folder '", 1});
  // /proc takes no new files, even from root.
  const auto r = RunProbebake("convert " + Quote(kExample) + " -o /proc/probebake-test.ktx2");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("cannot write '/proc/probebake-test.ktx2'"), std::string::npos) << r.err;
}

TEST(CliBadInput, FailedWriteLeavesThePreviousFileIntact) {
  // A failing run must not clobber an existing output with a partial one.
  TempDir dir;
  const std::string out = dir / "out.exr";
  std::ofstream(out) << "previous";
  const auto r = RunProbebake("convert " + Quote(dir / "missing.exr") + " -o " + Quote(out));
  EXPECT_EQ(r.exitCode, 1);
  std::ifstream in(out);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "previous");
}

TEST(Cli, SameBytesForAnyThreadCount) {
  TempDir dir;
  const std::string a = dir / "a.ktx2", b = dir / "b.ktx2";
  ASSERT_EQ(RunProbebake("convert " + Quote(kExample) + " -o " + Quote(a) + " -j1 -q --mips 0").exitCode, 0);
  ASSERT_EQ(RunProbebake("convert " + Quote(kExample) + " -o " + Quote(b) + " -j2 -q --mips 0").exitCode, 0);
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_FALSE(sa.empty());
  EXPECT_TRUE(sa == sb);
}

}  // namespace
}  // namespace probebake

namespace probebake {
namespace {

// 8/16-bit images go through OpenColorIO: the built-in config decodes sRGB, --colorspace
// overrides it, an unknown name is refused with the list, and $OCIO replaces the config.
TEST(CliColor, ColourSpacesThroughOpenColorIO) {
  TempDir dir;
  const std::string png = dir / "sky.png";
  ASSERT_EQ(RunProbebake("convert " + Quote(kExample) + " --size 64 -o " + Quote(png) + " -q").exitCode, 0);
  const auto mean = [](const std::string& json) { return std::stod(json.substr(json.find("\"mean\":") + 7)); };
  const auto srgb = RunProbebake("info --json " + Quote(png));
  const auto raw = RunProbebake("info --json --colorspace linear " + Quote(png));
  ASSERT_EQ(srgb.exitCode, 0) << srgb.err;
  ASSERT_EQ(raw.exitCode, 0) << raw.err;
  // Decoding sRGB makes mid-tones darker: the linear mean of the decoded map is lower.
  EXPECT_LT(mean(srgb.out), 0.8 * mean(raw.out)) << srgb.out << raw.out;
  const auto bad = RunProbebake("info --colorspace nonsense " + Quote(png));
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("unknown colour space 'nonsense' (the OCIO config has: linear, sRGB"), std::string::npos) << bad.err;

  // A user config with its own names, through $OCIO.
  const std::string config = dir / "config.ocio";
  std::ofstream(config) << "ocio_profile_version: 2\n"
                           "roles:\n  default: lin\n  scene_linear: lin\n"
                           "displays:\n  sRGB:\n    - !<View> {name: Raw, colorspace: lin}\n"
                           "colorspaces:\n"
                           "  - !<ColorSpace>\n    name: lin\n"
                           "  - !<ColorSpace>\n    name: srgb_tx\n"
                           "    to_scene_reference: !<ExponentWithLinearTransform> {gamma: 2.4, offset: 0.055}\n";
  const auto user = testing::Run("OCIO=" + Quote(config) + " " + Quote(PROBEBAKE_BINARY) + " info --json " + Quote(png));
  ASSERT_EQ(user.exitCode, 0) << user.err;
  EXPECT_NE(user.out.find("\"colorspace\":\"srgb_tx\""), std::string::npos) << user.out;
  EXPECT_NEAR(mean(user.out), mean(srgb.out), 1e-6 + 1e-4 * mean(srgb.out));
}

// TIFF (16-bit) and JPEG inputs, made by OpenImageIO's own oiiotool.
TEST(CliColor, ReadsTiffAndJpeg) {
  TempDir dir;
  const std::string png = dir / "sky.png";
  ASSERT_EQ(RunProbebake("convert " + Quote(kExample) + " --size 64 -o " + Quote(png) + " -q").exitCode, 0);
  for (const char* ext : {"tif", "jpg"}) {
    const std::string file = dir / (std::string("sky.") + ext);
    const auto make = testing::Run("oiiotool " + Quote(png) + (std::string(ext) == "tif" ? " -d uint16" : "") + " -o " + Quote(file));
    ASSERT_EQ(make.exitCode, 0) << make.err;
    const auto r = RunProbebake("convert " + Quote(file) + " -o " + Quote(dir / (std::string("out_") + ext + ".ktx2")) + " --json");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"input_layout\":\"latlong\""), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace probebake
