#pragma once
// Where a command's text results go: stdout, or with `-o FILE` a temporary renamed into place by
// Commit() (formats/atomic_file.h), so that a failed run never leaves half a result file.
#include <fstream>
#include <iostream>
#include <optional>
#include <ostream>
#include <string>

#include "probebake/formats/atomic_file.h"

namespace probebake::cli {

class TextOutput {
 public:
  explicit TextOutput(const std::string& path);  // "" = stdout
  std::ostream& Stream() { return file_ ? static_cast<std::ostream&>(stream_) : std::cout; }
  // Closes and renames the file into place; throws naming it when a write failed (a full disk).
  void Commit();

 private:
  std::string path_;
  std::optional<AtomicFile> file_;
  std::ofstream stream_;
};

}  // namespace probebake::cli
