#pragma once
// `probebake prefilter`: read an environment map, build its roughness mip chain (and optionally
// its irradiance map and the DFG table), and write them:
//   .ktx2 / .dds  one cube with every level; the roughness mapping, model and convention in the
//                 KTX2 key/value data, or in a JSON sidecar NAME.dds.json for DDS
//   .exr .hdr .png  one image per level and face: NAME_L<k>_px.EXT … NAME_L<k>_nz.EXT
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "probebake/formats/env_map_file.h"
#include "probebake/prefilter/chain_auto.h"
#include "probebake/prefilter/prefilter.h"

namespace probebake {

struct PrefilterSpec {
  std::string input, output;
  EnvReadOptions read;
  PrefilterOptions chain;
  bool reference = false;  // the brute-force convolution instead of sampling
  std::optional<PixelFormat> textureFormat;
  std::optional<ExrPixelType> exrPixelType;
  std::string irradianceOutput;  // empty: none
  IrradianceMethod irradianceMethod = IrradianceMethod::Sh9;
  int irradianceSize = 32;
  std::string brdfLutOutput;  // empty: none
  int brdfLutSize = 128;
  std::string gltfOutput;  // empty: none; else OUT.gltf with EXT_lights_image_based (formats/gltf_ibl.h)
  // --size auto / --levels auto: chosen from the map for this target (prefilter/chain_auto.h).
  bool autoSize = false, autoLevels = false;
  double autoError = 0.01;
};

struct PrefilterReport {
  std::vector<std::string> written, warnings;
  int levels = 0;
  double seconds = 0;
  double gltfIntensity = 1.0;                     // the light's intensity in the --gltf output
  int size = 0;                                   // level 0's face edge
  std::optional<ChainSizeChoice> sizeChoice;      // --size auto
  std::optional<ChainLevelsChoice> levelsChoice;  // --levels auto
};

PrefilterReport RunPrefilter(const PrefilterSpec& spec);

// Writes a chain as the output's extension says (see above); returns the files written. Takes
// the chain by value: a KTX2 or DDS texture is made of its levels, moved rather than copied.
std::vector<std::string> WriteChain(const std::string& path, std::vector<EnvMap> chain, const PrefilterOptions& options, bool reference,
                                    std::optional<PixelFormat> textureFormat = std::nullopt, std::optional<ExrPixelType> exrPixelType = std::nullopt,
                                    const std::map<std::string, std::string>& moreMetadata = {});

// The DFG table as an image: x = n·v from 0 to 1 (texel centres), y = roughness from 0 (top) to 1;
// R = A (the scale of F0), G = B (the bias), B = 0.
Image DfgTable(int size, int samples);

}  // namespace probebake
