#pragma once
// The 3-D textures `probebake probes --ktx2` writes beside a probe file (probebake-probes(5)):
// per grid set and coefficient c, NAME_SET_shC.ktx2, RGBA16F, nx × ny × nz texels, texel (i, j, k)
// = probe (i, j, k): RGB its coefficient c in the file's preset, A = 1 for a valid probe and 0 for
// one inside geometry (filled from its neighbours). This is what a shader reads (the GLSL in
// share/probebake/shaders/probebake_probes.glsl); ProbeTextures reads the same files on the CPU
// and samples them by the probe file's rule (ProbeFile::Sample: trilinear, invalid probes weighted
// out), so that it agrees with the probe file to half-float precision.
//
// The textures are read strictly (the KTX2 header, level index and key/value data as CubeChain
// checks them; one level, faceCount 1, KTXorientation "rdi", the grid's counts, finite texels, A
// 0 or 1); anything else throws Error naming the file.
#include <string>
#include <vector>

#include "probebake/runtime/probe_file.h"

namespace probebake::runtime {

class ProbeTextures {
 public:
  // The textures NAME.json lists (its "textures", paths beside it), for its grid sets; NAME.json
  // (and NAME.bin) give the grids' boxes and the preset.
  static ProbeTextures Read(const std::string& jsonPath);
  // One texture from bytes in memory: RGBA floats, i fastest, then j, then k; `name` names it in errors.
  static std::vector<float> ParseTexture(std::string_view bytes, const std::string& name, const std::array<int, 3>& counts);

  const ProbeFile& Description() const { return file_; }
  bool HasSet(size_t set) const { return set < texels_.size() && !texels_[set].empty(); }
  // Probe (i, j, k) of a grid set as the textures hold it (in the file's preset), and its A.
  ShCoeffs Stored(size_t set, int i, int j, int k) const;
  bool Valid(size_t set, int i, int j, int k) const;

  // Raw coefficients at p, the ProbeFile::Sample rule with validity from A; radiance and irradiance.
  ShCoeffs Sample(size_t set, const Vec3& p) const;
  Rgb Radiance(size_t set, const Vec3& p, const Vec3& d) const { return EvaluateRadiance(Sample(set, p), d); }
  Rgb Irradiance(size_t set, const Vec3& p, const Vec3& n) const { return EvaluateIrradiance(Sample(set, p), n); }

 private:
  const float* Texel(size_t set, int coefficient, int i, int j, int k) const;

  ProbeFile file_;
  std::vector<std::vector<std::vector<float>>> texels_;  // per set (empty: none), per coefficient: RGBA, i fastest
};

}  // namespace probebake::runtime
