#pragma once
// The prefiltered roughness chain `probebake prefilter -o NAME.ktx2` writes: a KTX2 cube
// (faceCount 6, KTXorientation "rd", faces +X −X +Y −Y +Z −Z), RGBA16F or RGBA32F, level 0 the
// mirror image and level k of N of perceptual roughness r = k/(N − 1) (GGX α = r²), as its
// key/value "probebake.roughness" says ("level k of N: perceptual roughness r = k/(N-1), ...").
// The reader is its own (no libktx, nothing of probebake's formats): it checks the header, the
// level index (each level of the size its dimensions give, inside the file, aligned, no two
// sharing bytes), the key/value data and that every texel is finite, and throws Error naming the
// file otherwise.
//
// Sample(d, r): the level position r(N − 1) clamped to [0, N − 1]; in each of the two levels
// around it, the nearest texel of the face d points at (CONVENTIONS.md "Cube map": major axis,
// ties to x then y then z; texel (s, t) at floor(s·size), floor(t·size)); then linear between the
// two levels. No filtering across texels or faces: a shader's seamless trilinear lookup differs
// from it by up to a texel's variation.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "probebake/runtime/sh.h"

namespace probebake::runtime {

inline constexpr uint32_t kMaxCubeChainFace = 16384;

class CubeChain {
 public:
  static CubeChain Read(const std::string& path);
  // From bytes in memory; `name` only names them in errors.
  static CubeChain Parse(std::string_view bytes, const std::string& name);

  int Size() const { return size_; }  // level 0's face edge
  int Levels() const { return int(levels_.size()); }
  int LevelSize(int level) const;        // max(1, Size() >> level); throws Error for a level not in the chain
  bool IsHalf() const { return half_; }  // RGBA16F (else RGBA32F)
  const std::map<std::string, std::string>& KeyValues() const { return keyValues_; }

  // The roughness of level k, and the (fractional) level of roughness r, clamped to the chain.
  double LevelRoughness(int level) const;
  double RoughnessToLevel(double roughness) const;

  // Texel (x, y) of face f (0 +X … 5 −Z) in `level`, RGB (A is dropped).
  Rgb Texel(int level, int face, int x, int y) const;
  // Nearest texel of direction d in one level, and the chain's value of d at roughness r (above).
  Rgb SampleLevel(const Vec3& d, int level) const;
  Rgb Sample(const Vec3& d, double roughness) const;

 private:
  int size_ = 0;
  bool half_ = true;
  std::vector<std::vector<float>> levels_;  // per level: face, row, texel, RGBA
  std::map<std::string, std::string> keyValues_;
};

// Face and (s, t) in [0, 1]² of direction d, CONVENTIONS.md "Cube map".
struct CubeTexelPoint {
  int face;
  double s, t;
};
CubeTexelPoint DirectionToCubeFace(const Vec3& d);

}  // namespace probebake::runtime
