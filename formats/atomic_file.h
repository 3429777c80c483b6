#pragma once
// How every output reaches the disk (README "Outputs and faults"):
// - It is written to a temporary `.STEM.probebake-PID-XXXXXX.EXT` beside its final name and
//   renamed into place, so an interrupted or failed run never leaves a half-written file under the
//   final name and the previous file survives a failed write. The temporary keeps the final
//   extension (OpenImageIO picks its writer by it) and names its writer's PID; the writer holds an
//   flock on it for its whole life. A SIGINT / SIGTERM / SIGHUP handler removes the temporaries
//   still open; after a SIGKILL, the next run writing the same name removes the temporaries of
//   that name whose writer is gone (PID not running and no flock held).
// - A symlink is followed to its target, which is replaced (as cp does); the link stays.
// - An existing output that is not a regular file (device node, FIFO, socket, folder) is refused.
// - An output that is one of the run's inputs (same device and inode, ProtectInput) is refused.
// - While an OutputBatch is open, Commit() only hands the file to it; the batch renames all its
//   files into place at once, holding an exclusive flock on each of their folders, so that two
//   runs writing the same set of files leave the whole set of one of them, never a mix.
#include <memory>
#include <string>
#include <vector>

namespace probebake {

class AtomicFile {
 public:
  // Fails up front (naming the path) when the folder does not exist or is not writable, or when
  // the output is refused (see above).
  explicit AtomicFile(const std::string& finalPath);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;

  const std::string& TempPath() const { return tempPath_; }
  const std::string& FinalPath() const { return finalPath_; }  // as the user named it
  void Commit();                                               // rename into place (or hand over to the open OutputBatch)

 private:
  friend void CommitTogether(std::vector<AtomicFile*> files);
  void RenameIntoPlace();
  std::string finalPath_;   // as given
  std::string targetPath_;  // what the rename replaces: finalPath_ with symlinks followed
  std::string tempPath_;
  int fd_ = -1;  // holds the flock that marks the temporary as live
  bool committed_ = false;
};

// Renames a set of files into place under an exclusive flock on each of their folders.
void CommitTogether(std::vector<AtomicFile*> files);

// A run's outputs, committed together (see above). One may be open at a time in a process; its
// destructor removes the temporaries of a batch that was never committed.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  void Commit();

 private:
  friend class AtomicFile;
  friend void CommitTogether(std::vector<AtomicFile*> files);
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

// Fails now, as the output's AtomicFile would at the end of the run (missing or read-only folder,
// a device or folder, one of the run's inputs), so that a job refuses before its work, not after.
// Leaves nothing behind.
void CheckWritable(const std::string& finalPath);

// Marks a file the run reads: an output that is the same file (device and inode) is refused.
// Missing files are ignored.
void ProtectInput(const std::string& path);

// Replaces, in a message, the name of any temporary this process made by its output's name, so
// that errors raised deep in a writer (OpenEXR, libpng, ...) name the file the user asked for.
std::string NameOutputsNotTemporaries(std::string message);

// Installs the signal handler once (the CLI calls it at start-up).
void InstallTemporaryFileCleanup();

}  // namespace probebake
