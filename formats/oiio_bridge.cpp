#include "probebake/formats/oiio_bridge.h"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <vector>

#include "probebake/core/error.h"

namespace probebake {
namespace fs = std::filesystem;

const OiioPluginApi& OiioPlugin(const std::string& forPath) {
  static const OiioPluginApi* api = nullptr;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    std::vector<fs::path> candidates;
    if (const char* dir = std::getenv("PROBEBAKE_PLUGIN_DIR")) candidates.push_back(fs::path(dir) / PROBEBAKE_OIIO_PLUGIN_FILE);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      candidates.push_back(exe.parent_path() / PROBEBAKE_OIIO_PLUGIN_FILE);
      candidates.push_back(exe.parent_path().parent_path() / PROBEBAKE_PLUGIN_INSTALL_DIR / PROBEBAKE_OIIO_PLUGIN_FILE);
      // probebake-bake lives one level deeper, in <prefix>/libexec/probebake.
      candidates.push_back(exe.parent_path().parent_path().parent_path() / PROBEBAKE_PLUGIN_INSTALL_DIR / PROBEBAKE_OIIO_PLUGIN_FILE);
    }
    std::string tried;
    for (const fs::path& p : candidates) {
      tried += (tried.empty() ? "" : ", ") + p.string();
      if (!fs::exists(p, ec)) continue;
      void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        failure = std::string("cannot load ") + p.string() + ": " + dlerror();
        return;
      }
      using Entry = const OiioPluginApi* (*)();
      auto entry = reinterpret_cast<Entry>(dlsym(handle, "probebake_oiio_plugin_api"));
      if (!entry || entry()->abiVersion != kOiioPluginAbiVersion) {
        failure = p.string() + " is not a matching probebake plugin";
        return;
      }
      api = entry();
      return;
    }
    failure = "the OpenImageIO plugin " PROBEBAKE_OIIO_PLUGIN_FILE " was not found (looked in " + tried + ")";
  });
  if (!api) throw Error("cannot handle '" + forPath + "': " + failure);
  return *api;
}

}  // namespace probebake
