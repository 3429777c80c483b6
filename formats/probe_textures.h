#pragma once
// `probes --ktx2`: each grid as 3D textures an engine uploads as they are: one RGBA16F KTX2 per
// coefficient, nx × ny × nz texels (x = i, y = j, z = k, so texel (i, j, k) is probe (i, j, k)),
// RGB the coefficient in the file's convention, A = 1 for a valid probe and 0 for an invalid one
// (filled from its neighbours). A shader reads coefficient c of a point by one trilinear fetch per
// texture at ((p − min) / (max − min) · (n − 1) + 0.5) / n, or by the runtime's rule (8 texels,
// invalid ones weighted out by A: runtime/shaders/probebake_probes.glsl).
#include <string>
#include <vector>

#include "probebake/transport/probe_bake.h"
#include "probebake/sh/convention.h"

namespace probebake {

struct ProbeTextureFile {
  size_t set;
  int coefficient;
  std::string path;
};

// The files --ktx2 writes beside NAME.json: NAME_<set name or index>_sh<i>.ktx2, grids only.
std::vector<ProbeTextureFile> ProbeTextureFiles(const std::string& jsonPath, const std::vector<ProbeSet>& sets, int coeffs);
void WriteProbeTextures(const std::vector<ProbeTextureFile>& files, const std::vector<ProbeSet>& sets, const ProbeBakeResult& result,
                        ShConvention convention);

}  // namespace probebake
