#include "formats/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "core/error.h"

namespace probebake {
namespace {

// Live temporaries, readable from a signal handler: fixed slots, no allocation there.
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
std::array<std::array<char, kPathMax>, kSlots> gTempPaths;
std::array<std::atomic<bool>, kSlots> gTempUsed;
std::mutex gTempMutex;

int Register(const std::string& path) {
  std::lock_guard<std::mutex> lock(gTempMutex);
  if (path.size() + 1 > kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i)
    if (!gTempUsed[i].load()) {
      std::memcpy(gTempPaths[i].data(), path.c_str(), path.size() + 1);
      gTempUsed[i].store(true);
      return i;
    }
  return -1;
}

void Unregister(int slot) {
  if (slot >= 0) gTempUsed[slot].store(false);
}

extern "C" void RemoveTemporariesAndDie(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (gTempUsed[i].load()) unlink(gTempPaths[i].data());
  signal(sig, SIG_DFL);
  raise(sig);
}

int SlotOf(const std::string& path) {
  std::lock_guard<std::mutex> lock(gTempMutex);
  for (int i = 0; i < kSlots; ++i)
    if (gTempUsed[i].load() && path == gTempPaths[i].data()) return i;
  return -1;
}

}  // namespace

void InstallTemporaryFileCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    signal(SIGINT, RemoveTemporariesAndDie);
    signal(SIGTERM, RemoveTemporariesAndDie);
    signal(SIGHUP, RemoveTemporariesAndDie);
  });
}

AtomicFile::AtomicFile(const std::string& finalPath) : finalPath_(finalPath) {
  namespace fs = std::filesystem;
  const fs::path p(finalPath);
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error("cannot write '" + finalPath + "': folder '" + dir.string() + "' does not exist");
  const std::string ext = p.extension().string();
  std::string pattern = (dir / ("." + p.stem().string() + ".probebake-XXXXXX" + ext)).string();
  const int fd = mkstemps(pattern.data(), int(ext.size()));
  if (fd < 0)
    throw Error("cannot write '" + finalPath + "': " + std::strerror(errno) + " (folder '" + dir.string() + "')");
  close(fd);
  tempPath_ = pattern;
  Register(tempPath_);
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : finalPath_(std::move(other.finalPath_)), tempPath_(std::move(other.tempPath_)), committed_(other.committed_) {
  other.committed_ = true;  // the moved-from object owns nothing any more
  other.tempPath_.clear();
}

AtomicFile::~AtomicFile() {
  if (committed_ || tempPath_.empty()) return;
  unlink(tempPath_.c_str());
  Unregister(SlotOf(tempPath_));
}

void AtomicFile::Commit() {
  if (std::rename(tempPath_.c_str(), finalPath_.c_str()) != 0)
    throw Error("cannot write '" + finalPath_ + "': rename failed: " + std::strerror(errno));
  // mkstemps creates the file 0600; an output should have the usual permissions.
  const mode_t mask = umask(0);
  umask(mask);
  chmod(finalPath_.c_str(), 0666 & ~mask);
  Unregister(SlotOf(tempPath_));
  committed_ = true;
}

}  // namespace probebake
