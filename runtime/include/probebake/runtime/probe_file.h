#pragma once
// The probe file `probebake probes` writes (probebake-probes(5)): NAME.json, which describes the
// sets and every probe, and NAME.bin beside it, float32 little-endian, probe-major (the sets in
// order, a grid with i fastest, then j, then k), then coefficient i = l(l+1)+m, then R, G, B, in
// the file's convention preset. Read strictly: every field the baker writes is checked (types,
// counts, ranges, finite numbers), NAME.bin must hold exactly the bytes the JSON says, and every
// coefficient must be finite; anything else throws Error naming the file and the field.
//
// Sampling a grid at a point p (Sample): p is clamped into the grid's box, and the coefficients of
// the 8 surrounding probes are blended trilinearly (CONVENTIONS.md "Probe grids": probe (i, j, k)
// at min + (i, j, k)(max − min)/(n − 1), an axis with one probe sits at the centre and contributes
// weight 1). Probes marked invalid (inside geometry) get weight 0 and the weights of the valid ones
// are renormalised to sum to 1; only when all of the (up to) 8 are invalid are their coefficients
// used with the plain trilinear weights — those are what the bake filled them with, the mean of
// their valid neighbours. An adaptive set is sampled as adaptive_set.h says. A point list has no cells: Sample gives the nearest valid probe
// (the nearest probe of all if none is valid), ties to the lower index.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "probebake/runtime/adaptive_set.h"
#include "probebake/runtime/sh.h"

namespace probebake::runtime {

// Limits a file must stay within (far above what a bake writes; they bound the reader's memory).
inline constexpr uint64_t kMaxProbeJsonBytes = uint64_t(256) << 20;
inline constexpr uint64_t kMaxProbeCount = uint64_t(1) << 24;

struct ProbeSetInfo {
  enum class Kind { Grid, Points, Adaptive } kind = Kind::Points;
  std::string name;
  size_t first = 0, count = 0;  // the set's probes in the binary
  // Grid only: the box, probes per axis, and the distance between neighbours (0 for one probe).
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  std::array<int, 3> counts{1, 1, 1};
  Vec3 spacing{0, 0, 0};
  std::vector<Vec3> points;      // point list only, as requested (the final positions are in ProbeInfo)
  AdaptiveIndirection adaptive;  // adaptive only (adaptive_set.h): its probes are the bricks
};

struct ProbeInfo {
  Vec3 position{0, 0, 0};  // final, after relocation
  bool valid = true, relocated = false, filled = false;
  double backfaceFraction = 0, noise = 0;
  uint64_t rays = 0;
};

struct ProbeTextureInfo {  // the --ktx2 3-D textures the JSON lists
  size_t set = 0;
  int coefficient = 0;
  std::string file;
};

class ProbeFile {
 public:
  // Reads NAME.json and NAME.bin beside it.
  static ProbeFile Read(const std::string& jsonPath);
  // The same from bytes in memory; `jsonName` and `binName` only name them in errors.
  static ProbeFile Parse(std::string_view json, std::string_view bin, const std::string& jsonName, const std::string& binName);

  int Coeffs() const { return coeffs_; }  // 4, 9 or 16
  runtime::Convention Convention() const { return convention_; }
  const std::vector<ProbeSetInfo>& Sets() const { return sets_; }
  const std::vector<ProbeInfo>& Probes() const { return probes_; }
  const std::vector<ProbeTextureInfo>& Textures() const { return textures_; }
  size_t ProbeCount() const { return probes_.size(); }

  // Probe `index` (over all sets, binary order): as stored (in the preset), and undone to raw.
  ShCoeffs Stored(size_t index) const;
  ShCoeffs Raw(size_t index) const;
  // The grid's probe (i, j, k), or index `i` of a point list or an adaptive set (j = k = 0).
  size_t ProbeIndex(size_t set, int i, int j, int k) const;

  // Raw coefficients at point p by the rule above. Throws Error for a non-finite p or a bad set.
  ShCoeffs Sample(size_t set, const Vec3& p) const;
  // The radiance arriving at p from direction d and the irradiance at p on a surface of normal n.
  Rgb Radiance(size_t set, const Vec3& p, const Vec3& d) const { return EvaluateRadiance(Sample(set, p), d); }
  Rgb Irradiance(size_t set, const Vec3& p, const Vec3& n) const { return EvaluateIrradiance(Sample(set, p), n); }

 private:
  // NAME.json alone (what the binary must hold is then known), and NAME.bin checked against it.
  static ProbeFile ParseDescription(std::string_view json, const std::string& jsonName);
  void DecodeBinary(std::string_view bin, const std::string& jsonName, const std::string& binName);

  int coeffs_ = 9;
  runtime::Convention convention_ = runtime::Convention::Raw;
  std::vector<ProbeSetInfo> sets_;
  std::vector<ProbeInfo> probes_;
  std::vector<ProbeTextureInfo> textures_;
  std::vector<float> coefficients_;  // probe-major, coefficient, RGB: NAME.bin as it is
};

// NAME.bin beside NAME.json (the baker's rule; the JSON's binary.file says the same).
std::string ProbeBinaryPath(const std::string& jsonPath);

}  // namespace probebake::runtime
