#include "ktx2_file.h"

#include <cmath>
#include <cstring>
#include <utility>

#include "probebake/runtime/error.h"

namespace probebake::runtime {
namespace {

constexpr unsigned char kIdentifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
constexpr uint32_t kVkR16G16B16A16Sfloat = 97, kVkR32G32B32A32Sfloat = 109;
constexpr uint64_t kHeaderBytes = 80, kLevelEntryBytes = 24;

// IEEE 754 binary16 → binary32, exactly (every half is a float).
float HalfToFloat(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000) << 16, exponent = (h >> 10) & 0x1F, mantissa = h & 0x3FF;
  uint32_t bits;
  if (exponent == 0x1F) {
    bits = sign | 0x7F800000u | (mantissa << 13);
  } else if (exponent != 0) {
    bits = sign | ((exponent + 112) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    bits = sign;
  } else {  // subnormal: m · 2^−24
    const float v = float(mantissa) * (1.0f / 16777216.0f);
    std::memcpy(&bits, &v, 4);
    bits |= sign;
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace

void Ktx2Bytes::Fail(const std::string& why) const { throw Error("cannot read '" + name_ + "': " + why); }

void Ktx2Bytes::Need(uint64_t offset, uint64_t length, const std::string& what) const {
  if (offset > b_.size() || b_.size() - offset < length) Fail("file is truncated (" + what + " ends past the end of the file)");
}

uint32_t Ktx2Bytes::U32(uint64_t at) const {
  Need(at, 4, "the header");
  const auto* p = reinterpret_cast<const unsigned char*>(b_.data() + at);
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

Ktx2Header ReadKtx2Header(const Ktx2Bytes& in) {
  if (in.Size() < kHeaderBytes || std::memcmp(in.At(0), kIdentifier, 12) != 0) in.Fail("not a KTX2 file");
  const uint32_t vkFormat = in.U32(12), typeSize = in.U32(16);
  Ktx2Header h;
  if (vkFormat == kVkR16G16B16A16Sfloat) h.half = true;
  else if (vkFormat == kVkR32G32B32A32Sfloat) h.half = false;
  else in.Fail("vkFormat " + std::to_string(vkFormat) + " is not RGBA16F (97) or RGBA32F (109)");
  const uint32_t channelBytes = h.half ? 2 : 4;
  if (typeSize != channelBytes) in.Fail("typeSize " + std::to_string(typeSize) + " is not " + std::to_string(channelBytes) + " for this vkFormat");
  h.width = in.U32(20);
  h.height = in.U32(24);
  h.depth = in.U32(28);
  h.layers = in.U32(32);
  h.faces = in.U32(36);
  h.levelCount = in.U32(40);
  h.scheme = in.U32(44);
  return h;
}

std::map<std::string, std::string> ReadKtx2KeyValues(const Ktx2Bytes& in, const Ktx2Header& header) {
  const uint64_t indexEnd = kHeaderBytes + kLevelEntryBytes * header.levelCount;
  in.Need(0, indexEnd, "the level index");
  const uint32_t dfdOffset = in.U32(48), dfdLength = in.U32(52), kvdOffset = in.U32(56), kvdLength = in.U32(60);
  if (dfdLength < 28) in.Fail("no Data Format Descriptor");
  in.Need(dfdOffset, dfdLength, "the Data Format Descriptor");
  if (in.U32(dfdOffset) != dfdLength) in.Fail("the Data Format Descriptor's total size is not its byte length");

  std::map<std::string, std::string> keyValues;
  if (kvdLength) {
    in.Need(kvdOffset, kvdLength, "the key/value data");
    uint64_t at = kvdOffset;
    const uint64_t end = uint64_t(kvdOffset) + kvdLength;
    while (at + 4 <= end) {
      const uint32_t length = in.U32(at);
      at += 4;
      if (length == 0 || length > end - at) in.Fail("broken key/value data");
      const std::string_view pair(in.At(at), length);
      const size_t nul = pair.find('\0');
      if (nul == std::string_view::npos || nul == 0) in.Fail("a key/value pair without its NUL-terminated key");
      std::string value(pair.substr(nul + 1));
      while (!value.empty() && value.back() == '\0') value.pop_back();
      keyValues[std::string(pair.substr(0, nul))] = value;
      at += (uint64_t(length) + 3) & ~uint64_t(3);
    }
  }
  return keyValues;
}

std::vector<std::vector<float>> ReadKtx2Levels(const Ktx2Bytes& in, const Ktx2Header& header,
                                               const std::function<uint64_t(uint32_t level)>& levelTexels,
                                               const std::function<std::string(uint32_t level, uint64_t texel)>& where) {
  const uint64_t indexEnd = kHeaderBytes + kLevelEntryBytes * header.levelCount;
  const uint64_t texelBytes = header.TexelBytes(), align = texelBytes;  // lcm(texel size, 4)
  // The level index, all of it checked before any texel is decoded.
  std::vector<std::pair<uint64_t, uint64_t>> ranges;
  for (uint32_t l = 0; l < header.levelCount; ++l) {
    const uint64_t entry = kHeaderBytes + kLevelEntryBytes * l;
    const uint64_t offset = in.U64(entry), length = in.U64(entry + 8), uncompressed = in.U64(entry + 16);
    const uint64_t expected = levelTexels(l) * texelBytes;
    const std::string level = "level " + std::to_string(l);
    if (length != expected || uncompressed != expected)
      in.Fail(level + " holds " + std::to_string(length) + " bytes (uncompressed " + std::to_string(uncompressed) + "), expected " +
              std::to_string(expected));
    if (offset < indexEnd) in.Fail(level + " starts inside the header or level index");
    if (offset % align) in.Fail(level + " starts at byte " + std::to_string(offset) + ", not a multiple of " + std::to_string(align));
    in.Need(offset, length, level);
    for (const auto& [begin, stop] : ranges)
      if (offset < stop && begin < offset + length) in.Fail(level + " overlaps another level");
    ranges.emplace_back(offset, offset + length);
  }
  std::vector<std::vector<float>> levels;
  for (uint32_t l = 0; l < header.levelCount; ++l) {
    const uint64_t offset = in.U64(kHeaderBytes + kLevelEntryBytes * l);
    const size_t values = size_t(levelTexels(l)) * 4;
    std::vector<float> level(values);
    const char* p = in.At(offset);
    for (size_t k = 0; k < values; ++k) {
      float v;
      if (header.half) {
        uint16_t h;
        std::memcpy(&h, p + 2 * k, 2);  // little-endian host (as the baker's own reader assumes)
        v = HalfToFloat(h);
      } else {
        std::memcpy(&v, p + 4 * k, 4);
      }
      if (!std::isfinite(v)) in.Fail(where(l, k / 4) + " is not a finite number");
      level[k] = v;
    }
    levels.push_back(std::move(level));
  }
  return levels;
}

}  // namespace probebake::runtime
