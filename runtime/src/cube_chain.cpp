#include "probebake/runtime/cube_chain.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "probebake/runtime/error.h"
#include "quote.h"
#include "read_bytes.h"

namespace probebake::runtime {
namespace {

constexpr unsigned char kIdentifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
constexpr uint32_t kVkR16G16B16A16Sfloat = 97, kVkR32G32B32A32Sfloat = 109;
constexpr uint64_t kHeaderBytes = 80, kLevelEntryBytes = 24;

class Bytes {
 public:
  Bytes(std::string_view b, const std::string& name) : b_(b), name_(name) {}
  [[noreturn]] void Fail(const std::string& why) const { throw Error("cannot read '" + name_ + "': " + why); }
  void Need(uint64_t offset, uint64_t length, const std::string& what) const {
    if (offset > b_.size() || b_.size() - offset < length) Fail("file is truncated (" + what + " ends past the end of the file)");
  }
  uint32_t U32(uint64_t at) const {
    Need(at, 4, "the header");
    const auto* p = reinterpret_cast<const unsigned char*>(b_.data() + at);
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
  }
  uint64_t U64(uint64_t at) const { return uint64_t(U32(at)) | uint64_t(U32(at + 4)) << 32; }
  const char* At(uint64_t at) const { return b_.data() + at; }
  uint64_t Size() const { return b_.size(); }

 private:
  std::string_view b_;
  const std::string& name_;
};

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

// "level k of N: perceptual roughness r = k/D, ..." → N (with D = N − 1), or 0 if it does not say so.
int RoughnessLevelCount(const std::string& value) {
  unsigned n = 0, d = 0;
  char tail = 0;
  if (std::sscanf(value.c_str(), "level k of %u: perceptual roughness r = k/%u%c", &n, &d, &tail) < 2) return 0;
  if (n < 1 || n > 64 || (n > 1 && d != n - 1)) return 0;
  return int(n);
}

// The face edge of `level` (< 32) of a chain `size` wide.
uint64_t Edge(uint32_t size, uint32_t level) { return std::max<uint64_t>(1, size >> level); }

}  // namespace

CubeTexelPoint DirectionToCubeFace(const Vec3& d) {
  const double ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
  int face;
  double sc, tc, major;
  if (ax >= ay && ax >= az) {
    major = ax;
    face = d[0] >= 0 ? 0 : 1;
    sc = d[0] >= 0 ? -d[2] : d[2];
    tc = -d[1];
  } else if (ay >= az) {
    major = ay;
    face = d[1] >= 0 ? 2 : 3;
    sc = d[0];
    tc = d[1] >= 0 ? d[2] : -d[2];
  } else {
    major = az;
    face = d[2] >= 0 ? 4 : 5;
    sc = d[2] >= 0 ? d[0] : -d[0];
    tc = -d[1];
  }
  if (!(major > 0)) return {0, 0.5, 0.5};  // the zero vector (or NaN): a defined answer
  return {face, 0.5 * (sc / major + 1.0), 0.5 * (tc / major + 1.0)};
}

CubeChain CubeChain::Read(const std::string& path) {
  // The largest chain the limits allow: 16384² RGBA32F faces with their mips, and some slack.
  const uint64_t most = uint64_t(kMaxCubeChainFace) * kMaxCubeChainFace * 6 * 16 * 4 / 3 + (uint64_t(1) << 20);
  const std::string bytes = ReadFileBytes(path, most);
  if (bytes.size() > most) throw Error("cannot read '" + path + "': larger than " + std::to_string(most) + " bytes, the largest chain this reader takes");
  return Parse(bytes, path);
}

CubeChain CubeChain::Parse(std::string_view data, const std::string& name) {
  const Bytes in(data, name);
  if (data.size() < kHeaderBytes || std::memcmp(data.data(), kIdentifier, 12) != 0) in.Fail("not a KTX2 file");
  const uint32_t vkFormat = in.U32(12), typeSize = in.U32(16), width = in.U32(20), height = in.U32(24), depth = in.U32(28);
  const uint32_t layers = in.U32(32), faces = in.U32(36), levelCount = in.U32(40), scheme = in.U32(44);
  CubeChain chain;
  if (vkFormat == kVkR16G16B16A16Sfloat) chain.half_ = true;
  else if (vkFormat == kVkR32G32B32A32Sfloat) chain.half_ = false;
  else in.Fail("vkFormat " + std::to_string(vkFormat) + " is not RGBA16F (97) or RGBA32F (109)");
  const uint32_t channelBytes = chain.half_ ? 2 : 4, texelBytes = 4 * channelBytes;
  if (typeSize != channelBytes) in.Fail("typeSize " + std::to_string(typeSize) + " is not " + std::to_string(channelBytes) + " for this vkFormat");
  if (faces != 6) in.Fail("faceCount " + std::to_string(faces) + ": not a cube");
  if (depth != 0 || layers != 0) in.Fail("a 3-D or array texture is not a roughness chain");
  if (width == 0 || width != height) in.Fail("a cube's faces must be square and not empty, these are " + std::to_string(width) + "x" + std::to_string(height));
  if (width > kMaxCubeChainFace) in.Fail("faces of " + std::to_string(width) + " texels, more than this reader takes (" + std::to_string(kMaxCubeChainFace) + ")");
  if (scheme != 0) in.Fail("supercompression scheme " + std::to_string(scheme) + " is not supported");
  int maxLevels = 1;
  while ((width >> maxLevels) >= 1) ++maxLevels;
  if (levelCount == 0 || levelCount > uint32_t(maxLevels))
    in.Fail("levelCount " + std::to_string(levelCount) + " (a " + std::to_string(width) + "² cube has 1 to " + std::to_string(maxLevels) + ")");
  chain.size_ = int(width);

  const uint64_t indexEnd = kHeaderBytes + kLevelEntryBytes * levelCount;
  in.Need(0, indexEnd, "the level index");
  const uint32_t dfdOffset = in.U32(48), dfdLength = in.U32(52), kvdOffset = in.U32(56), kvdLength = in.U32(60);
  if (dfdLength < 28) in.Fail("no Data Format Descriptor");
  in.Need(dfdOffset, dfdLength, "the Data Format Descriptor");
  if (in.U32(dfdOffset) != dfdLength) in.Fail("the Data Format Descriptor's total size is not its byte length");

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
      chain.keyValues_[std::string(pair.substr(0, nul))] = value;
      at += (uint64_t(length) + 3) & ~uint64_t(3);
    }
  }
  if (const auto o = chain.keyValues_.find("KTXorientation"); o != chain.keyValues_.end() && o->second != "rd")
    in.Fail("KTXorientation " + Quote(o->second) + " is not \"rd\"");
  const auto roughness = chain.keyValues_.find("probebake.roughness");
  if (roughness == chain.keyValues_.end()) in.Fail("no probebake.roughness key: not a probebake roughness chain");
  if (RoughnessLevelCount(roughness->second) != int(levelCount))
    in.Fail("probebake.roughness " + Quote(roughness->second) + " does not describe its " + std::to_string(levelCount) + " levels");

  // The level index, all of it checked before any texel is decoded.
  const uint64_t align = texelBytes;  // lcm(texel size, 4)
  std::vector<std::pair<uint64_t, uint64_t>> ranges;
  for (uint32_t l = 0; l < levelCount; ++l) {
    const uint64_t entry = kHeaderBytes + kLevelEntryBytes * l;
    const uint64_t offset = in.U64(entry), length = in.U64(entry + 8), uncompressed = in.U64(entry + 16);
    const uint64_t edge = uint64_t(Edge(width, l));
    const uint64_t expected = edge * edge * 6 * texelBytes;
    const std::string level = "level " + std::to_string(l);
    if (length != expected || uncompressed != expected)
      in.Fail(level + " holds " + std::to_string(length) + " bytes (uncompressed " + std::to_string(uncompressed) + "), expected " + std::to_string(expected));
    if (offset < indexEnd) in.Fail(level + " starts inside the header or level index");
    if (offset % align) in.Fail(level + " starts at byte " + std::to_string(offset) + ", not a multiple of " + std::to_string(align));
    in.Need(offset, length, level);
    for (const auto& [begin, stop] : ranges)
      if (offset < stop && begin < offset + length) in.Fail(level + " overlaps another level");
    ranges.emplace_back(offset, offset + length);
  }
  for (uint32_t l = 0; l < levelCount; ++l) {
    const uint64_t offset = in.U64(kHeaderBytes + kLevelEntryBytes * l);
    const size_t values = size_t(Edge(width, l)) * size_t(Edge(width, l)) * 6 * 4;
    std::vector<float> level(values);
    const char* p = in.At(offset);
    for (size_t k = 0; k < values; ++k) {
      float v;
      if (chain.half_) {
        uint16_t h;
        std::memcpy(&h, p + 2 * k, 2);  // little-endian host (as the baker's own reader assumes)
        v = HalfToFloat(h);
      } else {
        std::memcpy(&v, p + 4 * k, 4);
      }
      if (!std::isfinite(v)) {
        const size_t texel = k / 4, perFace = size_t(Edge(width, l)) * size_t(Edge(width, l));
        in.Fail("level " + std::to_string(l) + ", face " + std::to_string(texel / perFace) + ", texel " + std::to_string(texel % perFace) +
                " is not a finite number");
      }
      level[k] = v;
    }
    chain.levels_.push_back(std::move(level));
  }
  return chain;
}

int CubeChain::LevelSize(int level) const {
  if (level < 0 || level >= Levels())
    throw Error("level " + std::to_string(level) + " is not in the chain (" + std::to_string(Levels()) + " levels)");
  return size_ >> level > 0 ? size_ >> level : 1;
}

double CubeChain::LevelRoughness(int level) const { return Levels() > 1 ? double(level) / double(Levels() - 1) : 0.0; }

double CubeChain::RoughnessToLevel(double roughness) const {
  if (!(roughness > 0)) return 0.0;  // also NaN
  const double level = roughness * double(Levels() - 1);
  return level < double(Levels() - 1) ? level : double(Levels() - 1);
}

Rgb CubeChain::Texel(int level, int face, int x, int y) const {
  if (level < 0 || level >= Levels() || face < 0 || face > 5 || x < 0 || y < 0 || x >= LevelSize(level) || y >= LevelSize(level))
    throw Error("texel (" + std::to_string(level) + ", " + std::to_string(face) + ", " + std::to_string(x) + ", " + std::to_string(y) +
                ") is outside the chain");
  const size_t n = size_t(LevelSize(level));
  const float* t = levels_[size_t(level)].data() + 4 * ((size_t(face) * n + size_t(y)) * n + size_t(x));
  return {t[0], t[1], t[2]};
}

Rgb CubeChain::SampleLevel(const Vec3& d, int level) const {
  const CubeTexelPoint c = DirectionToCubeFace(d);
  const int n = LevelSize(level);
  auto texel = [n](double u) {
    const int i = int(std::floor(u * n));
    return i < 0 ? 0 : i >= n ? n - 1 : i;
  };
  return Texel(level, c.face, texel(c.s), texel(c.t));
}

Rgb CubeChain::Sample(const Vec3& d, double roughness) const {
  const double level = RoughnessToLevel(roughness);
  const int lo = int(level), hi = lo + 1 < Levels() ? lo + 1 : lo;
  const double f = level - lo;
  const Rgb a = SampleLevel(d, lo);
  if (f == 0 || hi == lo) return a;
  const Rgb b = SampleLevel(d, hi);
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

}  // namespace probebake::runtime
