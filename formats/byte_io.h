#pragma once
// Little-endian byte building and bounds-checked reading for the hand-written container formats.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/large_buffer.h"

namespace probebake {

class ByteWriter {
 public:
  void Bytes(const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    buf_.insert(buf_.end(), b, b + n);
  }
  void U32(uint32_t v) { Bytes(&v, 4); }  // x86-64 / AArch64 hosts are little-endian
  void U64(uint64_t v) { Bytes(&v, 8); }
  void PadTo(uint64_t alignment) {
    while (buf_.size() % alignment) buf_.push_back(0);
  }
  void Append(const ByteWriter& other) { Bytes(other.buf_.data(), other.buf_.size()); }
  void Grow(size_t n) { buf_.resize(buf_.size() + n); }
  void Reserve(size_t n) { buf_.reserve(n); }
  size_t Size() const { return buf_.size(); }
  uint8_t* Data() { return buf_.data(); }
  const std::vector<uint8_t, LargeBufferAllocator<uint8_t>>& Buffer() const { return buf_; }

 private:
  std::vector<uint8_t, LargeBufferAllocator<uint8_t>> buf_;
};

class ByteReader {
 public:
  ByteReader(const std::vector<uint8_t>& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  void Require(uint64_t n, const char* what) const {
    if (pos_ > bytes_.size() || bytes_.size() - pos_ < n)
      throw Error("cannot read '" + path_ + "': file is truncated (" + what + ")");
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
