#include "bake/text_output.h"

#include <cerrno>
#include <cstring>

#include "probebake/core/error.h"

namespace probebake::cli {

TextOutput::TextOutput(const std::string& path) : path_(path) {
  if (path.empty()) return;
  file_.emplace(path);
  stream_.open(file_->TempPath(), std::ios::binary);
  if (!stream_) throw Error("cannot write '" + path + "': " + std::strerror(errno));
}

void TextOutput::Commit() {
  if (!file_) return;
  stream_.close();
  if (!stream_) throw Error("cannot write '" + path_ + "' (disk full?)");
  file_->Commit();
}

}  // namespace probebake::cli
