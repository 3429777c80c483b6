#pragma once
// `prefilter --gltf OUT.gltf`: a glTF file holding one EXT_lights_image_based light, as Babylon.js
// loads it (tests/cli/babylon_ibl.cjs runs Babylon's own loader on it):
//   - specularImages: every level of the chain, six RGBD PNGs per level (image/rgbd.h), faces
//     +X −X +Y −Y +Z −Z in the standard cube orientation, written beside OUT.gltf as
//     OUT_specular_L<k>_<face>.png; level k has roughness k/(N − 1), as CONVENTIONS.md and the
//     extension both map it;
//   - irradianceCoefficients: the 9 coefficients of the level-0 map in the ext-ibl preset;
//   - the frame: Babylon puts a glTF scene x-mirrored into its left-handed world, so the faces
//     hold the map x-mirrored too, and the light matches the scene it is loaded with;
//   - intensity: 1, or the factor that brings the brightest texel down to RGBD's 255 (the
//     images and coefficients are divided by it), so nothing clips.
#include <string>
#include <vector>

#include "probebake/sphere/env_map.h"

namespace probebake {

struct GltfIblReport {
  std::vector<std::string> written;  // the images, then OUT.gltf
  double intensity = 1.0;
};

// `chain[k]` are cubes with power-of-two faces, level 0 the largest.
GltfIblReport WriteGltfIbl(const std::string& path, const std::vector<EnvMap>& chain);

}  // namespace probebake
