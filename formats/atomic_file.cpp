#include "probebake/formats/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "probebake/core/error.h"

namespace probebake {
namespace fs = std::filesystem;
namespace {

// Live temporaries, readable from a signal handler: fixed slots, no allocation there.
constexpr int kSlots = 512;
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

void Unregister(const std::string& path) {
  std::lock_guard<std::mutex> lock(gTempMutex);
  for (int i = 0; i < kSlots; ++i)
    if (gTempUsed[i].load() && path == gTempPaths[i].data()) gTempUsed[i].store(false);
}

extern "C" void RemoveTemporariesAndDie(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (gTempUsed[i].load()) unlink(gTempPaths[i].data());
  signal(sig, SIG_DFL);
  raise(sig);
}

// Every temporary this process made, and its output, for the messages (never shrinks: a
// message may be formed after the temporary is gone).
std::mutex gNamesMutex;
std::map<std::string, std::string> gTempToFinal;

// The run's inputs by device and inode, with the name to show.
std::mutex gInputsMutex;
std::map<std::pair<dev_t, ino_t>, std::string> gInputs;

std::mutex gBatchMutex;
OutputBatch* gBatch = nullptr;

std::string Why() { return std::strerror(errno); }

// `path` with every symlink on its last component followed (a dangling link gives the path it
// points to, which is then created, as cp does).
std::string FollowLinks(const std::string& path) {
  std::string target = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (lstat(target.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return target;
    std::array<char, PATH_MAX> buf;
    const ssize_t n = readlink(target.c_str(), buf.data(), buf.size() - 1);
    if (n < 0) throw Error("cannot write '" + path + "': cannot read the symlink: " + Why());
    const fs::path to(std::string(buf.data(), size_t(n)));
    target = to.is_absolute() ? to.string() : (fs::path(target).parent_path() / to).string();
  }
  throw Error("cannot write '" + path + "': too many levels of symlinks");
}

void RefuseInput(const std::string& finalPath, const std::string& targetPath) {
  struct stat st;
  if (stat(targetPath.c_str(), &st) != 0) return;
  std::lock_guard<std::mutex> lock(gInputsMutex);
  const auto it = gInputs.find({st.st_dev, st.st_ino});
  if (it != gInputs.end())
    throw UsageError("cannot write '" + finalPath + "': it is the input '" + it->second +
                     "' of this run (an output never replaces an input; name another output)");
}

// The umask, read without setting it (umask(2) can only set it, and other threads may be
// creating files): Linux shows it in /proc/self/status since 4.7.
mode_t ProcessUmask() {
  static const mode_t mask = [] {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtol(line.c_str() + 6, nullptr, 8));
    const mode_t m = umask(022);  // older kernels: the racy way, once
    umask(m);
    return m;
  }();
  return mask;
}

// Whether `pid` is a running process (a zombie is not: it has closed its files, flocks released).
bool ProcessRuns(long pid) {
  if (kill(pid_t(pid), 0) != 0 && errno == ESRCH) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const size_t paren = line.rfind(')');  // "PID (COMMAND) STATE ..."
  return !(paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] == 'Z');
}

// The names in `dir` that look like a temporary (".probebake-" in them), read once per folder
// and process: a batch of thousands of outputs in one folder must not read it thousands of times.
// Temporaries that appear later are a later run's to clean up.
std::mutex gFoldersMutex;
std::map<std::string, std::vector<std::string>> gTemporaryNames;

std::vector<std::string>& TemporaryNamesIn(const std::string& dir) {
  const auto [it, fresh] = gTemporaryNames.try_emplace(dir);
  if (fresh)
    if (DIR* d = opendir(dir.c_str())) {
      while (const dirent* e = readdir(d))
        if (std::strstr(e->d_name, ".probebake-")) it->second.push_back(e->d_name);
      closedir(d);
    }
  return it->second;
}

// Removes `.STEM.probebake-PID-XXXXXX.EXT` beside the output whose writer is gone: its PID runs
// no process here and nobody holds its flock (the flock also covers writers on other hosts of a
// shared file system, whose PIDs mean nothing here).
void RemoveStaleTemporaries(const std::string& dir, const std::string& stem, const std::string& ext) {
  const std::string prefix = "." + stem + ".probebake-";
  std::lock_guard<std::mutex> lock(gFoldersMutex);
  std::vector<std::string>& names = TemporaryNamesIn(dir);
  for (auto name = names.begin(); name != names.end();) {
    const bool removed = [&] {
      if (name->size() < prefix.size() + ext.size() + 8 || name->compare(0, prefix.size(), prefix) != 0 ||
          name->compare(name->size() - ext.size(), ext.size(), ext) != 0)
        return false;
      // PID, '-', six characters of mkstemps, then exactly the extension.
      const std::string rest = name->substr(prefix.size(), name->size() - prefix.size() - ext.size());
      const size_t dash = rest.find('-');
      if (dash == std::string::npos || dash == 0 || rest.size() - dash - 1 != 6 || rest.find_first_not_of("0123456789") != dash) return false;
      const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
      if (pid <= 0 || pid == long(getpid()) || ProcessRuns(pid)) return false;
      const std::string path = (fs::path(dir) / *name).string();
      const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
      if (fd < 0) return true;  // gone already
      const bool stale = flock(fd, LOCK_EX | LOCK_NB) == 0 && unlink(path.c_str()) == 0;
      close(fd);
      return stale;
    }();
    name = removed ? names.erase(name) : name + 1;
  }
}

// Exclusive flocks on folders, taken in name order so that two writers cannot deadlock.
class FolderLocks {
 public:
  explicit FolderLocks(const std::set<std::string>& folders) {
    for (const std::string& f : folders) {
      const int fd = open(f.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (fd < 0) continue;  // the rename will say why
      flock(fd, LOCK_EX);
      fds_.push_back(fd);
    }
  }
  ~FolderLocks() {
    for (int fd : fds_) close(fd);  // closing releases the lock
  }

 private:
  std::vector<int> fds_;
};

std::string FolderOf(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? "." : dir.string();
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

void ProtectInput(const std::string& path) {
  struct stat st;
  if (path.empty() || stat(path.c_str(), &st) != 0) return;
  std::lock_guard<std::mutex> lock(gInputsMutex);
  gInputs.emplace(std::make_pair(st.st_dev, st.st_ino), path);
}

std::string NameOutputsNotTemporaries(std::string message) {
  std::lock_guard<std::mutex> lock(gNamesMutex);
  for (const auto& [temp, final] : gTempToFinal)
    for (size_t at; (at = message.find(temp)) != std::string::npos;) message.replace(at, temp.size(), final);
  return message;
}

AtomicFile::AtomicFile(const std::string& finalPath) : finalPath_(finalPath), targetPath_(FollowLinks(finalPath)) {
  struct stat st;
  if (stat(targetPath_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw UsageError("cannot write '" + finalPath + "': it is a folder");
    if (!S_ISREG(st.st_mode))
      throw UsageError("cannot write '" + finalPath + "': it is a device, FIFO or socket; outputs are regular files (write one and copy it there)");
    RefuseInput(finalPath, targetPath_);
  }
  const fs::path p(targetPath_);
  const std::string dir = FolderOf(targetPath_);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error("cannot write '" + finalPath + "': folder '" + dir + "' does not exist");
  const std::string ext = p.extension().string(), stem = p.stem().string();
  RemoveStaleTemporaries(dir, stem, ext);
  std::string pattern = (fs::path(dir) / ("." + stem + ".probebake-" + std::to_string(getpid()) + "-XXXXXX" + ext)).string();
  fd_ = mkostemps(pattern.data(), int(ext.size()), O_CLOEXEC);
  if (fd_ < 0) throw Error("cannot write '" + finalPath + "': " + Why() + " (folder '" + dir + "')");
  flock(fd_, LOCK_EX);
  tempPath_ = pattern;
  Register(tempPath_);
  std::lock_guard<std::mutex> lock(gNamesMutex);
  gTempToFinal[tempPath_] = finalPath_;
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : finalPath_(std::move(other.finalPath_)),
      targetPath_(std::move(other.targetPath_)),
      tempPath_(std::move(other.tempPath_)),
      fd_(std::exchange(other.fd_, -1)),
      committed_(other.committed_) {
  other.committed_ = true;  // the moved-from object owns nothing any more
  other.tempPath_.clear();
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !tempPath_.empty()) {
    unlink(tempPath_.c_str());
    Unregister(tempPath_);
  }
  if (fd_ >= 0) close(fd_);
}

void CheckWritable(const std::string& finalPath) { const AtomicFile probe(finalPath); }

void AtomicFile::RenameIntoPlace() {
  RefuseInput(finalPath_, targetPath_);  // inputs registered after this file was opened
  // mkstemps creates the file 0600: an output replacing a file keeps that file's permissions,
  // a new one gets the usual 0666 less the umask.
  struct stat st;
  const mode_t mode = stat(targetPath_.c_str(), &st) == 0 ? (st.st_mode & 07777) : (0666 & ~ProcessUmask());
  if (fd_ >= 0) fchmod(fd_, mode);
  if (std::rename(tempPath_.c_str(), targetPath_.c_str()) != 0) throw Error("cannot write '" + finalPath_ + "': rename failed: " + Why());
  Unregister(tempPath_);
  committed_ = true;
  if (fd_ >= 0) close(std::exchange(fd_, -1));
}

void AtomicFile::Commit() {
  {
    std::lock_guard<std::mutex> lock(gBatchMutex);
    if (gBatch) {
      gBatch->files_.push_back(std::make_unique<AtomicFile>(std::move(*this)));
      finalPath_ = gBatch->files_.back()->finalPath_;  // still named for the caller
      return;
    }
  }
  RenameIntoPlace();
}

void CommitTogether(std::vector<AtomicFile*> files) {
  {
    std::lock_guard<std::mutex> lock(gBatchMutex);
    if (gBatch) {
      for (AtomicFile* f : files) {
        gBatch->files_.push_back(std::make_unique<AtomicFile>(std::move(*f)));
        f->finalPath_ = gBatch->files_.back()->finalPath_;
      }
      return;
    }
  }
  std::set<std::string> folders, targets;
  for (const AtomicFile* f : files) {
    folders.insert(FolderOf(f->targetPath_));
    std::error_code ec;
    if (!targets.insert(fs::weakly_canonical(f->targetPath_, ec).string()).second)
      throw UsageError("cannot write '" + f->finalPath_ + "': the run names it twice among its outputs");
  }
  const FolderLocks locks(folders);
  for (AtomicFile* f : files) f->RenameIntoPlace();
}

OutputBatch::OutputBatch() {
  std::lock_guard<std::mutex> lock(gBatchMutex);
  PROBEBAKE_CHECK(!gBatch, "internal: two output batches open at once");
  gBatch = this;
}

OutputBatch::~OutputBatch() {
  std::lock_guard<std::mutex> lock(gBatchMutex);
  if (gBatch == this) gBatch = nullptr;
  // files_ go with the batch: uncommitted ones remove their temporaries.
}

void OutputBatch::Commit() {
  {
    std::lock_guard<std::mutex> lock(gBatchMutex);
    gBatch = nullptr;
  }
  std::vector<AtomicFile*> files;
  for (auto& f : files_) files.push_back(f.get());
  CommitTogether(files);
}

}  // namespace probebake
