#include "probebake/runtime/cube_chain.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "probebake/runtime/error.h"
#include "ktx2_file.h"
#include "quote.h"
#include "read_bytes.h"

namespace probebake::runtime {
namespace {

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
  if (bytes.size() > most)
    throw Error("cannot read '" + path + "': larger than " + std::to_string(most) + " bytes, the largest chain this reader takes");
  return Parse(bytes, path);
}

CubeChain CubeChain::Parse(std::string_view data, const std::string& name) {
  const Ktx2Bytes in(data, name);
  const Ktx2Header h = ReadKtx2Header(in);
  CubeChain chain;
  chain.half_ = h.half;
  const uint32_t width = h.width, levelCount = h.levelCount;
  if (h.faces != 6) in.Fail("faceCount " + std::to_string(h.faces) + ": not a cube");
  if (h.depth != 0 || h.layers != 0) in.Fail("a 3-D or array texture is not a roughness chain");
  if (width == 0 || width != h.height)
    in.Fail("a cube's faces must be square and not empty, these are " + std::to_string(width) + "x" + std::to_string(h.height));
  if (width > kMaxCubeChainFace)
    in.Fail("faces of " + std::to_string(width) + " texels, more than this reader takes (" + std::to_string(kMaxCubeChainFace) + ")");
  if (h.scheme != 0) in.Fail("supercompression scheme " + std::to_string(h.scheme) + " is not supported");
  int maxLevels = 1;
  while ((width >> maxLevels) >= 1) ++maxLevels;
  if (levelCount == 0 || levelCount > uint32_t(maxLevels))
    in.Fail("levelCount " + std::to_string(levelCount) + " (a " + std::to_string(width) + "² cube has 1 to " + std::to_string(maxLevels) + ")");
  chain.size_ = int(width);

  chain.keyValues_ = ReadKtx2KeyValues(in, h);
  if (const auto o = chain.keyValues_.find("KTXorientation"); o != chain.keyValues_.end() && o->second != "rd")
    in.Fail("KTXorientation " + Quote(o->second) + " is not \"rd\"");
  const auto roughness = chain.keyValues_.find("probebake.roughness");
  if (roughness == chain.keyValues_.end()) in.Fail("no probebake.roughness key: not a probebake roughness chain");
  if (RoughnessLevelCount(roughness->second) != int(levelCount))
    in.Fail("probebake.roughness " + Quote(roughness->second) + " does not describe its " + std::to_string(levelCount) + " levels");

  chain.levels_ = ReadKtx2Levels(
      in, h, [width](uint32_t l) { return Edge(width, l) * Edge(width, l) * 6; },
      [width](uint32_t l, uint64_t texel) {
        const uint64_t perFace = Edge(width, l) * Edge(width, l);
        return "level " + std::to_string(l) + ", face " + std::to_string(texel / perFace) + ", texel " + std::to_string(texel % perFace);
      });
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
