#pragma once
// The parts of reading an uncompressed KTX 2.0 file that the cube chain and the probes' 3-D
// textures share: the header, the key/value data and the levels, RGBA16F or RGBA32F, each step
// checked and failing with Error("cannot read 'NAME': ..."). The callers check the shape between
// the steps (faces, depth, levels), so that a file is told what is wrong with it in that order.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace probebake::runtime {

class Ktx2Bytes {
 public:
  Ktx2Bytes(std::string_view b, const std::string& name) : b_(b), name_(name) {}
  [[noreturn]] void Fail(const std::string& why) const;
  void Need(uint64_t offset, uint64_t length, const std::string& what) const;
  uint32_t U32(uint64_t at) const;
  uint64_t U64(uint64_t at) const { return uint64_t(U32(at)) | uint64_t(U32(at + 4)) << 32; }
  const char* At(uint64_t at) const { return b_.data() + at; }
  uint64_t Size() const { return b_.size(); }

 private:
  std::string_view b_;
  const std::string& name_;
};

struct Ktx2Header {
  uint32_t width = 0, height = 0, depth = 0, layers = 0, faces = 0, levelCount = 0, scheme = 0;
  bool half = true;  // RGBA16F, else RGBA32F
  uint32_t TexelBytes() const { return half ? 8 : 16; }
};

// The identifier, vkFormat (RGBA16F or RGBA32F) and typeSize; the rest of the header as it is.
Ktx2Header ReadKtx2Header(const Ktx2Bytes& in);
// The level index present, the Data Format Descriptor's size, and the key/value pairs.
std::map<std::string, std::string> ReadKtx2KeyValues(const Ktx2Bytes& in, const Ktx2Header& header);
// Every level, RGBA floats: the whole level index is checked first (level l holds levelTexels(l)
// texels, past the index, aligned, inside the file, no two overlapping), then every value must be
// finite (`where(l, texel)` names a bad one in the message).
std::vector<std::vector<float>> ReadKtx2Levels(const Ktx2Bytes& in, const Ktx2Header& header,
                                               const std::function<uint64_t(uint32_t level)>& levelTexels,
                                               const std::function<std::string(uint32_t level, uint64_t texel)>& where);

}  // namespace probebake::runtime
