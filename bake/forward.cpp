#include "bake/forward.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "probebake/core/error.h"

namespace probebake::cli {
namespace {

std::vector<char*> arguments;

}  // namespace

void RememberArguments(int argc, char** argv) { arguments.assign(argv, argv + argc); }

int RunInBaker() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (const char* dir = std::getenv("PROBEBAKE_PLUGIN_DIR")) candidates.push_back(fs::path(dir) / "probebake-bake");
  if (!ec) {
    candidates.push_back(exe.parent_path() / "probebake-bake");                                                // the build tree
    candidates.push_back(exe.parent_path().parent_path() / PROBEBAKE_LIBEXEC_INSTALL_DIR / "probebake-bake");  // installed
  }
  std::string tried;
  std::vector<char*> argv = arguments;
  argv.push_back(nullptr);
  for (const fs::path& p : candidates) {
    tried += (tried.empty() ? "" : ", ") + p.string();
    if (!fs::exists(p, ec)) continue;
    execv(p.c_str(), argv.data());
    throw Error("cannot run " + p.string() + ": " + std::strerror(errno));
  }
  throw Error("the probe baker probebake-bake was not found (looked in " + tried + ")");
}

}  // namespace probebake::cli
