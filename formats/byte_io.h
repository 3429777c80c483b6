#pragma once
// Little-endian byte building and bounds-checked reading for the hand-written container formats.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "probebake/core/error.h"
#include "probebake/core/large_buffer.h"

namespace probebake {

// Builds little-endian bytes in memory or, given a path, streams them to that file in 1 MiB
// pieces, so that writing a texture never holds a second copy of it.
class ByteWriter {
 public:
  ByteWriter() = default;
  explicit ByteWriter(const std::string& path);
  ~ByteWriter();
  ByteWriter(const ByteWriter&) = delete;
  ByteWriter& operator=(const ByteWriter&) = delete;

  void Bytes(const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    buf_.insert(buf_.end(), b, b + n);
    if (file_ && buf_.size() >= kFlushBytes) Flush();
  }
  void U32(uint32_t v) { Bytes(&v, 4); }  // x86-64 / AArch64 hosts are little-endian
  void U64(uint64_t v) { Bytes(&v, 8); }
  void PadTo(uint64_t alignment) {
    while (Size() % alignment) buf_.push_back(0);
  }
  void Append(const ByteWriter& inMemory) { Bytes(inMemory.buf_.data(), inMemory.buf_.size()); }
  uint64_t Size() const { return flushed_ + buf_.size(); }  // bytes written so far
  // Streams only: writes what is left and closes the file, throwing on any error.
  void Finish();

 private:
  static constexpr size_t kFlushBytes = size_t(1) << 20;
  void Flush();
  std::string path_;
  std::FILE* file_ = nullptr;
  uint64_t flushed_ = 0;
  std::vector<uint8_t, LargeBufferAllocator<uint8_t>> buf_;  // a stream's 1 MiB: one huge page to fault in, not 256 pages
};

class ByteReader {
 public:
  ByteReader(const std::vector<uint8_t>& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  void Require(uint64_t n, const char* what) const {
    if (pos_ > bytes_.size() || bytes_.size() - pos_ < n) throw Error("cannot read '" + path_ + "': file is truncated (" + what + ")");
  }
  uint32_t U32() {
    Require(4, "header");
    uint32_t v;
    std::memcpy(&v, bytes_.data() + pos_, 4);
    pos_ += 4;
    return v;
  }
  uint64_t U64() {
    Require(8, "header");
    uint64_t v;
    std::memcpy(&v, bytes_.data() + pos_, 8);
    pos_ += 8;
    return v;
  }
  void Seek(uint64_t pos) { pos_ = pos; }
  uint64_t Position() const { return pos_; }

 private:
  const std::vector<uint8_t>& bytes_;
  std::string path_;
  uint64_t pos_ = 0;
};

}  // namespace probebake
