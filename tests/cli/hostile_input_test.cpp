// Hostile inputs through the command line, as a user would meet them: the hand-built files of
// tests/hostile (cases.txt says what each must do) and every input the fuzzers found
// (tests/fuzz/regressions/TARGET/). Each run is bounded in time and address space, and must end
// with an exit code, never a signal, and at most one line on stderr, which names the file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PROBEBAKE_UNDER_ASAN 1
#endif
#endif

// 6 GB of address space (the OpenImageIO plugin maps ~2 GB of libraries) and 60 s. Under ASan
// (tests/sanitize/run.sh), whose shadow memory needs terabytes of address space, ASan's own caps
// instead: no allocation above 6 GB (it fails as bad_alloc would), and an abort past 6 GB resident.
testing::CommandResult RunBounded(const std::string& arguments) {
#ifdef PROBEBAKE_UNDER_ASAN
  const char* options = std::getenv("ASAN_OPTIONS");
  const std::string limit =
      "ASAN_OPTIONS=" +
      Quote(std::string(options ? options : "") + ":max_allocation_size_mb=6000:hard_rss_limit_mb=6000:allocator_may_return_null=1") + " ";
#else
  const std::string limit = "ulimit -v 6000000; ";
#endif
  return testing::Run(limit + "exec timeout -s KILL 60 " + Quote(PROBEBAKE_BINARY) + " " + arguments);
}

std::string Substitute(std::string text, const std::string& file, const std::string& dir) {
  const std::pair<std::string, std::string> keys[] = {
      {"{dir}", Quote(dir)}, {"{room}", Quote(testing::SourcePath("examples/room.gltf"))}, {"{}", Quote(file)}};
  for (const auto& [key, value] : keys)
    for (size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, key.size(), value);
  return text;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

// A clean failure: exit 1 or 2, one line on stderr naming the file, no libpng chatter, no output.
void ExpectCleanFailure(const testing::CommandResult& r, const std::string& file, const std::string& fragment, const fs::path& dir) {
  EXPECT_TRUE(r.exitCode == 1 || r.exitCode == 2) << "exit " << r.exitCode << " (124/137: timeout or killed, >128: signal)\n" << r.err;
  const std::vector<std::string> lines = Lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find(file), std::string::npos) << "the message does not name the file: " << lines[0];
  EXPECT_NE(lines[0].find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << lines[0];
  EXPECT_EQ(lines[0].find("libpng"), std::string::npos) << lines[0];
  size_t outputs = 0;
  for (const auto& e : fs::directory_iterator(dir / "out")) outputs += e.is_regular_file();
  EXPECT_EQ(outputs, 0u) << "a failed run left an output";
}

TEST(HostileInput, HandBuiltFilesFailCleanly) {
  std::ifstream table(testing::SourcePath("tests/hostile/cases.txt"));
  ASSERT_TRUE(table) << "tests/hostile/cases.txt is missing";
  int cases = 0;
  for (std::string line; std::getline(table, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t a = line.find(" | "), b = line.find(" | ", a + 3);
    ASSERT_NE(b, std::string::npos) << "bad line in cases.txt: " << line;
    const std::string name = line.substr(0, a), args = line.substr(a + 3, b - a - 3), fragment = line.substr(b + 3);
    SCOPED_TRACE(name + ": probebake " + args);
    testing::TempDir dir;
    fs::create_directory(dir.Path() / "out");
    const std::string file = dir / name;  // a copy, so that relative URIs resolve inside the scratch folder
    fs::copy_file(testing::SourcePath("tests/hostile/" + name), file);
    ExpectCleanFailure(RunBounded(Substitute(args, file, (dir.Path() / "out").string())), file, fragment, dir.Path());
    ++cases;
  }
  EXPECT_GE(cases, 30);
}

// A floor of two triangles whose buffer sits in `bufferUri`, relative to the glTF.
void WriteFloorWithBuffer(const fs::path& gltf, const std::string& bufferUri, const fs::path& buffer) {
  const float positions[] = {-5, 0, -5, 5, 0, -5, 5, 0, 5, -5, 0, -5, 5, 0, 5, -5, 0, 5};
  std::ofstream(buffer, std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof positions);
  std::ofstream(gltf) << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": 72}], "buffers": [{"byteLength": 72, "uri": ")"
                      << bufferUri << R"("}]})";
}

TEST(HostileInput, UrisOutsideTheAssetsFolderNeedTheFlag) {
  testing::TempDir dir;
  fs::create_directories(dir.Path() / "scene");
  fs::create_directory(dir.Path() / "out");
  const std::string gltf = (dir.Path() / "scene/floor.gltf").string();
  WriteFloorWithBuffer(gltf, "../floor.bin", dir.Path() / "floor.bin");
  const std::string args = "probes " + Quote(gltf) + " --points 0,1,0 --rays 16 -q -o " + Quote(dir / "out/p.json");
  ExpectCleanFailure(RunBounded(args), gltf, "buffer 0 names '../floor.bin', outside the asset's folder", dir.Path());
  const testing::CommandResult allowed = RunBounded(args + " --allow-outside-uris");
  EXPECT_EQ(allowed.exitCode, 0) << allowed.err;
  EXPECT_TRUE(fs::exists(dir.Path() / "out/p.bin"));
  // Inside the folder it needs no flag; a symlink leading out of it does.
  WriteFloorWithBuffer(gltf, "floor.bin", dir.Path() / "scene/floor.bin");
  EXPECT_EQ(RunBounded(args).exitCode, 0);
  fs::remove(dir.Path() / "scene/floor.bin");
  fs::create_symlink(dir.Path() / "floor.bin", dir.Path() / "scene/floor.bin");
  fs::remove_all(dir.Path() / "out");
  fs::create_directory(dir.Path() / "out");
  ExpectCleanFailure(RunBounded(args), gltf, "outside the asset's folder", dir.Path());
}

// What each fuzz target's findings are replayed through: a command that reads the whole file.
std::string ReplayCommand(const std::string& target) {
  if (target == "gltf" || target == "glb") return "probes {} --points 0,1,0 --rays 16 -q -o {dir}/p.json";
  if (target == "bake_description") return "probes {room} --bake {} --points 0,1,0 --rays 16 -q -o {dir}/p.json";
  return "sh {} -q";
}

TEST(HostileInput, FuzzFindingsFailCleanly) {
  const fs::path root = testing::SourcePath("tests/fuzz/regressions");
  int replayed = 0;
  for (const auto& targetDir : fs::directory_iterator(root)) {
    if (!targetDir.is_directory()) continue;
    const std::string target = targetDir.path().filename().string();
    if (target.rfind("runtime_", 0) == 0) continue;  // the runtime library's: tests/runtime/fuzz_findings_test.cpp
    const std::string ext = target == "bake_description" ? ".json" : "." + target;
    for (const auto& input : fs::directory_iterator(targetDir.path())) {
      if (input.path().filename() == "README.md") continue;
      SCOPED_TRACE(input.path().string());
      testing::TempDir dir;
      fs::create_directory(dir.Path() / "out");
      const std::string file = dir / ("finding" + ext);
      fs::copy_file(input.path(), file);
      const testing::CommandResult r = RunBounded(Substitute(ReplayCommand(target), file, (dir.Path() / "out").string()));
      if (r.exitCode == 0) continue;  // the input was valid after all: no crash is what counts
      ExpectCleanFailure(r, file, "", dir.Path());
      ++replayed;
    }
  }
  SUCCEED() << replayed << " findings replayed";
}

}  // namespace
}  // namespace probebake
