#include "probebake/formats/byte_io.h"

#include <cerrno>

namespace probebake {

ByteWriter::ByteWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw Error("cannot write '" + path + "': " + std::strerror(errno));
  buf_.reserve(kFlushBytes + 4096);
}

ByteWriter::~ByteWriter() {
  if (file_) std::fclose(file_);
}

void ByteWriter::Flush() {
  if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), file_) != buf_.size())
    throw Error("cannot write '" + path_ + "': " + std::strerror(errno) + " (disk full?)");
  flushed_ += buf_.size();
  buf_.clear();
}

void ByteWriter::Finish() {
  Flush();
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw Error("cannot write '" + path_ + "': " + std::strerror(errno));
}

}  // namespace probebake
