#pragma once
// Helpers shared by the tests: a per-test temporary directory, running the built binary, and
// the independent KTX2 / DDS readers in ../shared/tools/texcheck.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "probebake/core/math.h"
#include "probebake/sphere/env_map.h"

namespace probebake::testing {

// A fresh directory for the running test, removed when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& Path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exitCode = -1;
  std::string out, err;
};
// Runs a shell command line, capturing stdout and stderr.
CommandResult Run(const std::string& commandLine);
// Runs the built probebake binary with the given argument string.
CommandResult RunProbebake(const std::string& arguments);

std::string SourcePath(const std::string& relative);  // inside the project
std::string SharedPath(const std::string& relative);  // inside ../shared
bool SharedAvailable();

// node ../shared/tools/texcheck/<tool> FILE ARGS; returns the result (exit 0 = valid).
CommandResult RunTexcheck(const std::string& tool, const std::string& file, const std::string& args = "");

std::string Quote(const std::string& s);
// The whole of a file's bytes ("" when it cannot be read).
std::string FileText(const std::filesystem::path& path);

// The real corpus that accuracy tests sweep (tests/corpus/README.md): the 18 Poly Haven HDRIs of
// npm @pmndrs/assets (512×256 half DWAB, decoded into the build tree by .ci/deps), the three
// 1024×512 maps of ../shared/data, and `sun30k`, the shipped courtyard with one texel of a
// 30,000-nit sun. Throws, naming the fix, when the decoded HDRIs are missing: the sweep must
// not silently shrink.
struct CorpusMap {
  std::string name;
  std::string path;  // empty for the made map
};
std::vector<CorpusMap> CorpusMaps();
// The made map: examples/courtyard.exr with texel (kSunColumn, kSunRow) set to 30,000 nits.
constexpr int kSunColumn = 700, kSunRow = 140;
constexpr float kSunNits = 30000.0f;
// Reads a map as `sh`, `prefilter` and `probes` do by default: NaN, Inf and negative texels set
// to 0.
EnvMap ReadSanitizedMap(const std::string& path);
// Reads a corpus map as a lat-long EnvMap, sanitised as ReadSanitizedMap does.
EnvMap ReadCorpusMap(const CorpusMap& map);
// The corpus map of that name, read as ReadCorpusMap does; throws when there is none.
EnvMap ReadCorpusMapNamed(const std::string& name);

// A w×h EXR of one constant grey.
void WriteConstantExr(const std::string& path, int w, int h, float value, bool half = false);
// A valid small EXR whose dataWindow then claims w × h texels: the reader must refuse it before
// allocating.
void WriteExrClaimingSize(const std::string& path, int w, int h);

}  // namespace probebake::testing

namespace glm {
inline std::ostream& operator<<(std::ostream& os, const dvec3& v) { return os << "(" << v.x << ", " << v.y << ", " << v.z << ")"; }
inline std::ostream& operator<<(std::ostream& os, const dvec2& v) { return os << "(" << v.x << ", " << v.y << ")"; }
}  // namespace glm
