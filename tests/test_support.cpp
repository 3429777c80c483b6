#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "probebake/formats/env_map_file.h"
#include "probebake/formats/exr_file.h"
#include "probebake/image/sanitize.h"

namespace probebake::testing {
namespace fs = std::filesystem;

TempDir::TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "probebake";
  for (char& c : name)
    if (c == '/') c = '_';
  std::string pattern = (fs::temp_directory_path() / (name + ".XXXXXX")).string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult Run(const std::string& commandLine) {
  TempDir dir;
  const std::string out = (dir.Path() / "stdout").string(), err = (dir.Path() / "stderr").string();
  const std::string full = "(" + commandLine + ") </dev/null >" + Quote(out) + " 2>" + Quote(err);
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = FileText(out);
  r.err = FileText(err);
  return r;
}

CommandResult RunProbebake(const std::string& arguments) { return Run(Quote(PROBEBAKE_BINARY) + " " + arguments); }

std::string SourcePath(const std::string& relative) { return (fs::path(PROBEBAKE_SOURCE_DIR) / relative).string(); }
std::string SharedPath(const std::string& relative) { return (fs::path(PROBEBAKE_SHARED_DIR) / relative).string(); }
bool SharedAvailable() { return fs::exists(SharedPath("CONVENTIONS.md")); }

CommandResult RunTexcheck(const std::string& tool, const std::string& file, const std::string& args) {
  const fs::path modules = PROBEBAKE_TEXCHECK_NODE_MODULES;
  std::string env =
      "KTX_PARSE_PATH=" + Quote((modules / "ktx-parse/dist/index.mjs").string()) + " PARSE_DDS_PATH=" + Quote((modules / "parse-dds").string()) + " ";
  return Run(env + "node " + Quote(SharedPath("tools/texcheck/" + tool)) + " " + Quote(file) + " " + args);
}

void WriteConstantExr(const std::string& path, int w, int h, float value, bool half) {
  Image im(w, h);
  for (size_t t = 0; t < im.TexelCount(); ++t)
    for (int c = 0; c < 3; ++c) im.Data()[4 * t + c] = value;
  ImageWriteOptions o;
  o.exrPixelType = half ? ExrPixelType::Half : ExrPixelType::Float;
  WriteExr(path, im, o);
}

void WriteExrClaimingSize(const std::string& path, int w, int h) {
  WriteConstantExr(path, 64, 32, 1.0f);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), {});
  const std::string key = std::string("dataWindow\0box2i\0", 17);
  const size_t at = bytes.find(key);
  if (at == std::string::npos) throw std::runtime_error("no dataWindow in " + path);
  const int32_t box[4] = {0, 0, w - 1, h - 1};
  f.seekp(std::streamoff(at + key.size() + 4));
  f.write(reinterpret_cast<const char*>(box), sizeof box);
}

}  // namespace probebake::testing

namespace probebake::testing {

std::vector<CorpusMap> CorpusMaps() {
  const fs::path hdri = PROBEBAKE_CORPUS_DIR;
  std::vector<CorpusMap> maps;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(hdri, ec))
    if (entry.path().extension() == ".exr") maps.push_back({entry.path().stem().string(), entry.path().string()});
  if (maps.size() < 18)
    throw std::runtime_error("the real HDRI corpus is missing or incomplete in " + hdri.string() + " (" + std::to_string(maps.size()) +
                             " of 18 maps): run `sh .ci/deps` (README command 2)");
  std::sort(maps.begin(), maps.end(), [](const CorpusMap& a, const CorpusMap& b) { return a.name < b.name; });
  if (!SharedAvailable()) throw std::runtime_error("../shared/data is missing: the corpus needs its three 1024×512 maps");
  for (const char* name : {"courtyard", "studio", "sunset"})
    maps.push_back({std::string("shared-") + name, SharedPath("data/" + std::string(name) + ".exr")});
  maps.push_back({"sun30k", ""});
  return maps;
}

EnvMap ReadSanitizedMap(const std::string& path) {
  LoadedEnvMap loaded = ReadEnvMap(path, {});
  std::vector<std::string> warnings;
  SanitizeTexels(loaded.map.faces, path, NanPolicy::Zero, warnings);
  return std::move(loaded.map);
}

EnvMap ReadCorpusMap(const CorpusMap& map) {
  EnvMap read = ReadSanitizedMap(map.path.empty() ? SourcePath("examples/courtyard.exr") : map.path);
  if (map.path.empty()) {
    float* sun = read.faces[0].Texel(kSunColumn, kSunRow);
    for (int c = 0; c < 3; ++c) sun[c] = kSunNits;
  }
  return read;
}

EnvMap ReadCorpusMapNamed(const std::string& name) {
  for (const CorpusMap& m : CorpusMaps())
    if (m.name == name) return ReadCorpusMap(m);
  throw std::runtime_error("no corpus map " + name);
}

}  // namespace probebake::testing
