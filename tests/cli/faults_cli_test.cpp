// Faults a user's machine throws at the outputs (issue 11, "Lost data"), each injected for real:
// a full disk (RLIMIT_FSIZE through the shell's `ulimit -f`: the same failed write(2) as ENOSPC,
// without privileges), /dev/full on stdout, symlinks and FIFOs as -o, outputs that are inputs,
// concurrent writers of one multi-file output, and a writer killed by SIGKILL. Then the values a
// bake or a half-float writer must not turn into Inf / NaN, and the flag ranges shared with the
// bake description (formats/bake_limits.h).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <thread>

#include "bake/gltf_writer.h"
#include "bake/scene_builders.h"
#include "probebake/formats/exr_file.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunProbebake;
// A shell command line (testing::Run; the name Run belongs to a TEST's own class).
testing::CommandResult Shell(const std::string& commandLine) { return testing::Run(commandLine); }
using testing::TempDir;
using testing::WriteConstantExr;

const std::string kBinary = Quote(PROBEBAKE_BINARY);
const std::string kFaultsExample = testing::SourcePath("examples/courtyard.exr");

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::vector<std::string> Temporaries(const TempDir& dir) {
  std::vector<std::string> t;
  for (const auto& e : fs::directory_iterator(dir.Path()))
    if (e.path().filename().string().find(".probebake-") != std::string::npos) t.push_back(e.path().filename().string());
  return t;
}

// Runs probebake with files limited to `blocks` × 512 bytes (dash's unit), SIGXFSZ ignored so
// that write(2) fails with EFBIG instead of killing the process: a disk that fills up.
testing::CommandResult RunOnFullDisk(const std::string& arguments, int blocks = 1) {
  return Shell("ulimit -f " + std::to_string(blocks) + "; trap '' XFSZ; " + kBinary + " " + arguments);
}

TEST(CliFaults, AFullDiskFailsAndKeepsThePreviousFile) {
  TempDir dir;
  for (const char* ext : {"png", "exr", "hdr", "ktx2", "dds"}) {
    const std::string out = dir / (std::string("sky.") + ext);
    ASSERT_EQ(RunProbebake("convert " + Quote(kFaultsExample) + " -o " + Quote(out) + " --size 8 -q").exitCode, 0) << ext;
    const std::string before = testing::FileText(out);
    const auto r = RunOnFullDisk("convert " + Quote(kFaultsExample) + " -o " + Quote(out) + " --size 64 -q");
    EXPECT_EQ(r.exitCode, 1) << ext << ": " << r.err;
    EXPECT_NE(r.err.find("'" + out + "'"), std::string::npos) << ext << ": the message names the output: " << r.err;
    EXPECT_EQ(r.err.find(".probebake-"), std::string::npos) << ext << ": not the temporary: " << r.err;
    EXPECT_EQ(testing::FileText(out), before) << ext << ": the previous file must survive";
    EXPECT_TRUE(Temporaries(dir).empty()) << ext;
  }
  // A chain of PNG faces (prefilter), the whole set kept.
  const std::string chain = dir / "chain.png";
  ASSERT_EQ(RunProbebake("prefilter " + Quote(kFaultsExample) + " -o " + Quote(chain) + " --size 4 --samples 4 -q").exitCode, 0);
  const std::string face = dir / "chain_L0_px.png", before = testing::FileText(face);
  const auto r = RunOnFullDisk("prefilter " + Quote(kFaultsExample) + " -o " + Quote(chain) + " --size 64 --samples 4 -q");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(testing::FileText(face), before);
  EXPECT_TRUE(Temporaries(dir).empty());
}

TEST(CliFaults, AFailedWriteToStandardOutputFails) {
  for (const std::string& args : {"sh " + Quote(kFaultsExample), "info --json " + Quote(kFaultsExample), "info " + Quote(kFaultsExample)}) {
    const auto r = Shell(kBinary + " " + args + " > /dev/full");
    EXPECT_EQ(r.exitCode, 1) << args;
    EXPECT_NE(r.err.find("cannot write to standard output"), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_EQ(Shell(kBinary + " sh " + Quote(kFaultsExample) + " > /dev/null").exitCode, 0);
}

TEST(CliFaults, SymlinksAreFollowedAndFifosRefused) {
  TempDir dir;
  fs::create_directory(dir / "real");
  const std::string target = dir / "real/sky.exr", link = dir / "link.exr";
  WriteText(target, "old");
  fs::create_symlink("real/sky.exr", link);  // relative, as ln -s makes them
  auto r = RunProbebake("convert " + Quote(kFaultsExample) + " -o " + Quote(link) + " --size 8 -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link)) << "the link itself must stay";
  EXPECT_NE(testing::FileText(target), "old") << "the link's target is replaced";
  EXPECT_EQ(ReadExr(target).image.Width(), 16);
  EXPECT_TRUE(Temporaries(dir).empty());

  const std::string dangling = dir / "dangling.exr";
  fs::create_symlink("real/new.exr", dangling);
  ASSERT_EQ(RunProbebake("convert " + Quote(kFaultsExample) + " -o " + Quote(dangling) + " --size 8 -q").exitCode, 0);
  EXPECT_TRUE(fs::is_symlink(dangling));
  EXPECT_TRUE(fs::is_regular_file(dir / "real/new.exr")) << "a dangling link's target is created, as cp does";

  const std::string fifo = dir / "pipe.exr";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  r = RunProbebake("convert " + Quote(kFaultsExample) + " -o " + Quote(fifo) + " --size 8 -q");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("device, FIFO or socket"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  r = RunProbebake("convert " + Quote(kFaultsExample) + " -o " + Quote(dir.Path().string()) + " --size 8 -q");
  EXPECT_NE(r.exitCode, 0);
}

// The decoded bytes of a glTF's embedded buffer, to put them in a file of their own.
std::string DecodeBase64(const std::string& s) {
  const std::string abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  int bits = 0, value = 0;
  for (char c : s) {
    const size_t k = abc.find(c);
    if (k == std::string::npos) continue;
    value = value << 6 | int(k);
    if ((bits += 6) >= 8) out += char((value >> (bits -= 8)) & 0xff);
  }
  return out;
}

// A closed box whose buffer is the external file `buffer` beside the .gltf.
std::string SceneWithExternalBuffer(const TempDir& dir, const std::string& buffer) {
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(s, {0.5, 0.5, 0.5}, {1, 1, 1}), true);
  nlohmann::json j = nlohmann::json::parse(testing::GltfText(s));
  const std::string uri = j["buffers"][0]["uri"];
  WriteText(dir / buffer, DecodeBase64(uri.substr(uri.find(',') + 1)));
  j["buffers"][0]["uri"] = buffer;
  std::string path = dir / "level.gltf";  // not const: the return moves it
  WriteText(path, j.dump());
  return path;
}

TEST(CliFaults, AnOutputThatIsAnInputIsRefused) {
  TempDir dir;
  const std::string map = dir / "map.exr";
  fs::copy_file(kFaultsExample, map);
  const std::string original = testing::FileText(map);
  fs::create_symlink("map.exr", dir / "alias.exr");
  fs::create_hard_link(map, dir / "hard.exr");
  for (const std::string& args :
       {"convert " + Quote(map) + " -o " + Quote(map), "convert " + Quote(map) + " -o " + Quote(dir / "alias.exr"),
        "convert " + Quote(dir / "hard.exr") + " -o " + Quote(map), "prefilter " + Quote(map) + " -o " + Quote(map) + " --size 4",
        "sh " + Quote(map) + " --reconstruct " + Quote(dir / "{}.exr"), "sh " + Quote(map) + " -o " + Quote(map)}) {
    const auto r = RunProbebake(args + " -q");
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_EQ(testing::FileText(map), original) << args;
    EXPECT_NE(r.err.find("it is the input"), std::string::npos) << args << ": " << r.err;
  }
  // Two outputs of one run that are the same file.
  auto twice =
      RunProbebake("prefilter " + Quote(map) + " -o " + Quote(dir / "c.ktx2") + " --size 4 --samples 1 --irradiance " + Quote(dir / "./c.ktx2"));
  EXPECT_EQ(twice.exitCode, 2) << twice.err;
  EXPECT_NE(twice.err.find("names it twice"), std::string::npos) << twice.err;
  EXPECT_FALSE(fs::exists(dir / "c.ktx2"));
  // The scene's own buffer, the bake description.
  const std::string scene = SceneWithExternalBuffer(dir, "buf7.bin");
  const std::string buffer = testing::FileText(dir / "buf7.bin");
  auto r = RunProbebake("probes " + Quote(scene) + " --points 0,0,0 --rays 16 -o " + Quote(dir / "buf7.json") + " -q");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("it is the input"), std::string::npos) << r.err;
  EXPECT_EQ(testing::FileText(dir / "buf7.bin"), buffer);
  const std::string bake = dir / "d.json";
  WriteText(bake, R"({"probes": [{"points": [[0, 0, 0]]}], "rays": 16})");
  r = RunProbebake("probes " + Quote(scene) + " --bake " + Quote(bake) + " -o " + Quote(bake) + " -q");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("it is the input"), std::string::npos) << r.err;
  r = RunProbebake("capture " + Quote(scene) + " --sky " + Quote(map) + " --at 0,0,0 --size 4 --samples 1 -o " + Quote(map));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(testing::FileText(map), original);
  // The scene still bakes when the outputs are elsewhere.
  r = RunProbebake("probes " + Quote(scene) + " --bake " + Quote(bake) + " -o " + Quote(dir / "probes.json") + " -q");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(Temporaries(dir).empty());
}

// Runs `command` (IN standing for its input) twice at once, from constant w×h inputs of radiance 1
// and 2, for `rounds` rounds; after each, `outputValues` reads the first texel of every output file,
// and all of them must come from the same run.
void ExpectOneRunsOutputs(const TempDir& dir, int w, int h, const std::string& command, int rounds,
                          const std::function<std::set<float>()>& outputValues) {
  const std::string one = dir / "one.exr", two = dir / "two.exr";
  WriteConstantExr(one, w, h, 1.0f, false);
  WriteConstantExr(two, w, h, 2.0f, false);
  auto run = [&](const std::string& input) {
    std::string c = command;
    c.replace(c.find("IN"), 2, Quote(input));
    return kBinary + " " + c;
  };
  for (int round = 0; round < rounds; ++round) {
    ASSERT_EQ(Shell(run(one) + " & " + run(two) + " & wait").exitCode, 0);
    ASSERT_EQ(outputValues().size(), 1u) << "round " << round << ": outputs of both runs";
  }
}

TEST(CliFaults, ConcurrentWritersOfOneSetLeaveOneRunsSet) {
  // Two runs writing the same six faces at once: every face must come from the same run.
  TempDir dir;
  ExpectOneRunsOutputs(dir, 16, 8, "convert IN -o " + Quote(dir / "sky.exr") + " --to faces --size 2 -q", 6, [&] {
    std::set<float> seen;
    for (const char* f : {"px", "nx", "py", "ny", "pz", "nz"}) seen.insert(ReadExr(dir / (std::string("sky_") + f + ".exr")).image.Data()[0]);
    return seen;
  });
  EXPECT_TRUE(Temporaries(dir).empty());
}

TEST(CliFaults, ConcurrentPrefiltersLeaveOneRunsChain) {
  // Each level used to be committed on its own: 3 of 10 such rounds mixed the two runs
  // (tests/bench/concurrent_writers.sh BINARY 16 10 on the starting commit).
  TempDir dir;
  ExpectOneRunsOutputs(dir, 128, 64, "prefilter IN -o " + Quote(dir / "chain.exr") + " --size 16 --samples 1 -q", 10, [&] {
    std::set<float> seen;
    for (const auto& e : fs::directory_iterator(dir.Path()))
      if (e.path().filename().string().rfind("chain_L", 0) == 0) seen.insert(std::round(ReadExr(e.path()).image.Data()[0]));
    return seen;
  });
}

TEST(CliFaults, StaleTemporariesOfAKilledWriterAreRemoved) {
  TempDir dir;
  // A writer with a long way to go (the example map 300 times on one thread, seconds of work),
  // killed as soon as its temporary appears.
  const std::string out = dir / "results.txt";
  const std::string binary = PROBEBAKE_BINARY;
  std::vector<std::string> args = {binary, "sh", "-q", "-j", "1", "-o", out};
  for (int k = 0; k < 300; ++k) args.push_back(kFaultsExample);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, binary.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  std::vector<std::string> temps;
  for (int k = 0; k < 2000 && temps.empty(); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    temps = Temporaries(dir);
  }
  ASSERT_EQ(temps.size(), 1u) << "the writer made no temporary";
  EXPECT_NE(temps[0].find(".results.probebake-" + std::to_string(pid) + "-"), std::string::npos) << temps[0];
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer ended before it was killed";
  EXPECT_EQ(Temporaries(dir), temps) << "SIGKILL cannot clean up";

  // A temporary of the same name whose writer is alive (this test), and one of another output.
  const std::string live = ".results.probebake-" + std::to_string(getpid()) + "-abcdef.txt";
  const std::string other = ".others.probebake-" + std::to_string(pid) + "-abcdef.txt";
  WriteText(dir / live, "live");
  WriteText(dir / other, "other");
  const auto r = RunProbebake("sh " + Quote(kFaultsExample) + " -o " + Quote(out));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / temps[0])) << "the dead writer's temporary is removed";
  EXPECT_TRUE(fs::exists(dir / live)) << "a live writer's temporary stays";
  EXPECT_TRUE(fs::exists(dir / other)) << "another output's temporary stays";
  EXPECT_NE(testing::FileText(out).find("coefficients"), std::string::npos);
}

TEST(CliFaults, TexelsAboveTheLargestHalfAreClampedWithAWarning) {
  TempDir dir;
  const std::string in = dir / "bright.exr";
  WriteConstantExr(in, 16, 8, 1e5f, false);
  const std::string exr = dir / "out.exr";
  auto r = RunProbebake("convert " + Quote(in) + " -o " + Quote(exr) + " --size 4");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("above 65504"), std::string::npos) << r.err;
  const DecodedImage d = ReadExr(exr);
  for (size_t t = 0; t < d.image.TexelCount(); ++t) ASSERT_EQ(d.image.Data()[4 * t], 65504.0f) << t;
  for (const char* ext : {"ktx2", "dds"}) {
    const std::string tex = dir / (std::string("out.") + ext);
    r = RunProbebake("convert " + Quote(in) + " -o " + Quote(tex) + " --size 4 --mips 0");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("above 65504"), std::string::npos) << r.err;
    const auto info = RunProbebake("info --json " + Quote(tex));
    const auto j = nlohmann::json::parse(info.out);
    EXPECT_NEAR(double(j["luminance"]["max"]), 65504.0, 1.0) << ext << ": " << info.out;
  }
  r = RunProbebake("prefilter " + Quote(in) + " -o " + Quote(dir / "chain.ktx2") + " --size 4 --samples 1");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("above 65504"), std::string::npos) << r.err;
  // 32-bit outputs keep the value, and say nothing.
  r = RunProbebake("convert " + Quote(in) + " -o " + Quote(exr) + " --size 4 --format float");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("65504"), std::string::npos) << r.err;
  EXPECT_NEAR(ReadExr(exr).image.Data()[0], 1e5f, 1.0f);
}

std::string FurnaceSceneWithLamp(const TempDir& dir, double lightIntensity = 0) {
  Scene s;
  testing::AddBox(s, {-1, -1, -1}, {1, 1, 1}, testing::AddMaterial(s, {0.5, 0.5, 0.5}, {1, 1, 1}), true);
  if (lightIntensity > 0) {
    Light l;
    l.name = "lamp";
    l.type = LightType::Point;
    l.position = {0, 0.5, 0};
    l.intensity = lightIntensity;
    s.lights.push_back(l);
  }
  std::string path = dir / (lightIntensity > 0 ? "lit.gltf" : "furnace.gltf");  // not const: the return moves it
  testing::WriteGltf(path, s);
  return path;
}

// Each setting: one flag value and one description value out of the range in
// formats/bake_limits.h. The flag is a usage error (2), the description a bad file (1), and both
// say the same range.
TEST(CliFaults, FlagsAndTheBakeDescriptionShareOneValidation) {
  TempDir dir;
  const std::string scene = FurnaceSceneWithLamp(dir), out = dir / "p.json";
  struct Case {
    const char* flag;
    const char* key;
    const char* value;
    const char* range;
  };
  for (const Case& c :
       {Case{"--bounces", "bounces", "1000000", "between 0 and 64"}, Case{"--bounces", "bounces", "-1", "between 0 and 64"},
        Case{"--rays", "rays", "200000000", "between 4 and 16777216"}, Case{"--rays", "rays", "0", "between 4 and 16777216"},
        Case{"--backface-threshold", "backface_threshold", "5", "between 0 and 1"}, Case{"--max-rays", "max_rays", "2", "between 4 and 16777216"},
        Case{"--noise-target", "noise_target", "-1", "between 0 and 1000"}}) {
    const auto flag = RunProbebake("probes " + Quote(scene) + " --points 0,0,0 -o " + Quote(out) + " " + c.flag + " " + c.value);
    EXPECT_EQ(flag.exitCode, 2) << c.flag << " " << c.value << ": " << flag.err;
    EXPECT_NE(flag.err.find(c.range), std::string::npos) << c.flag << ": " << flag.err;
    const std::string bake = dir / "bad.json";
    WriteText(bake, std::string(R"({"probes": [{"points": [[0, 0, 0]]}], ")") + c.key + "\": " + c.value + "}");
    const auto file = RunProbebake("probes " + Quote(scene) + " --bake " + Quote(bake) + " -o " + Quote(out));
    EXPECT_EQ(file.exitCode, 1) << c.key << " " << c.value << ": " << file.err;
    EXPECT_NE(file.err.find(c.range), std::string::npos) << c.key << ": " << file.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliFaults, ValuesThatWouldBakeInfOrNanAreRejectedUpFront) {
  TempDir dir;
  const std::string scene = FurnaceSceneWithLamp(dir), out = dir / "p.json";
  const std::string probes = "probes " + Quote(scene) + " -o " + Quote(out) + " ";
  for (const std::string& args :
       {probes + "--points 0,0,0 --sky-intensity inf", probes + "--points 0,0,0 --sky-intensity nan", probes + "--points 0,0,0 --seed -7",
        probes + "--points 0,0,0 --store cube --store-samples 0", probes + "--points 0,0,0 --store cube --store-samples -5",
        probes + "--points nan,1,0", probes + "--points inf,1,0", probes + "--points 1e308,1,0", probes + "--grid -1e308,0,0:1e308,1,1:2,2,2",
        probes + "--points 0,0,0 --sky-color 1e308,1,1", probes + "--points 0,0,0 --ambient 1,inf,1",
        "capture " + Quote(scene) + " --at 1e308,1,0 -o " + Quote(dir / "c.exr"),
        "capture " + Quote(scene) + " --at 0,0,0 --prefilter-samples -1 -o " + Quote(dir / "c.exr"),
        "sh " + Quote(kFaultsExample) + " --reconstruct " + Quote(dir / "r.exr") + " --reconstruct-size 1"}) {
    const auto r = RunProbebake(args);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
    EXPECT_LT(r.err.size(), 400u) << args << ": one clear line: " << r.err;
  }
  for (const char* description : {R"({"probes": [{"points": [[1e308, 0, 0]]}]})",
                                  R"({"probes": [{"grid": {"min": [-1e308, 0, 0], "max": [1e308, 1, 1], "counts": [2, 2, 2]}}]})",
                                  R"({"probes": [{"points": [[0, 0, 0]]}], "environment": {"color": [1e308, 1, 1]}})",
                                  R"({"probes": [{"points": [[0, 0, 0]]}], "ambient": [1e308, 0, 0]})",
                                  R"({"probes": [{"points": [[0, 0, 0]]}], "environment": {"map": "x.exr", "intensity": 1e308}})"}) {
    WriteText(dir / "bad.json", description);
    const auto r = RunProbebake(probes + "--bake " + Quote(dir / "bad.json"));
    EXPECT_EQ(r.exitCode, 1) << description << ": " << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  }
  // A sky too bright for 32-bit floats once baked, seen from outside the box: nothing written.
  const std::string sky = dir / "blinding.exr";
  WriteConstantExr(sky, 16, 8, 3e38f, false);
  for (const std::string& args :
       {probes + "--points 0,5,0 --rays 16 --sky " + Quote(sky) + " --sky-intensity 1e9",
        "capture " + Quote(scene) + " --at 0,5,0 --size 2 --samples 1 --sky " + Quote(sky) + " --sky-intensity 1e9 -o " + Quote(dir / "c.exr")}) {
    const auto r = RunProbebake(args);
    EXPECT_EQ(r.exitCode, 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("too bright"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "c.exr"));
  EXPECT_FALSE(fs::exists(out));
  // A light too bright for 32-bit floats: named, and nothing written.
  const auto r = RunProbebake("probes " + Quote(FurnaceSceneWithLamp(dir, 1e20)) + " --points 0,0,0 --rays 16 -o " + Quote(out));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("lamp"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "p.bin"));
}

TEST(CliFaults, EveryCommandsThreadCountIsChecked) {
  for (const char* cmd : {"convert x.exr -o y.exr", "info x.exr", "sh x.exr", "prefilter x.exr -o y.ktx2", "probes s.gltf -o p.json",
                          "capture s.gltf --at 0,0,0 -o c.exr"}) {
    const auto r = RunProbebake(std::string(cmd) + " -j -1");
    EXPECT_EQ(r.exitCode, 2) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("between 0 and 4096"), std::string::npos) << cmd << ": " << r.err;
    EXPECT_LT(r.err.size(), 300u) << cmd << ": " << r.err;
  }
}

}  // namespace
}  // namespace probebake
