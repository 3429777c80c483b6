#pragma once
// Every output is written to a temporary file beside its final name and renamed into place, so
// an interrupted or failed run never leaves a half-written file under the final name. The
// temporary keeps the final extension (OpenImageIO picks its writer by it). A SIGINT / SIGTERM
// handler removes the temporaries that are still open before the process dies.
#include <string>

namespace probebake {

class AtomicFile {
 public:
  // Fails up front (naming the path) when the folder does not exist or is not writable.
  explicit AtomicFile(const std::string& finalPath);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;

  const std::string& TempPath() const { return tempPath_; }
  const std::string& FinalPath() const { return finalPath_; }
  void Commit();  // rename into place

 private:
  std::string finalPath_, tempPath_;
  bool committed_ = false;
};

// Installs the signal handler once (the CLI calls it at start-up).
void InstallTemporaryFileCleanup();

}  // namespace probebake
