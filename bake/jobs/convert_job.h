#pragma once
// `probebake convert`: read an environment map, check its texels, resample it into another
// layout and size, and write it. The one function the command calls.
#include <optional>
#include <string>
#include <vector>

#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/resample/resample.h"

namespace probebake {

struct ConvertSpec {
  std::string input, output;
  EnvReadOptions read;
  std::optional<EnvStorage> to;  // default: .ktx2/.dds → cube, otherwise lat-long
  int size = 0;                  // 0 = keep the input's texel count (nearest power of two)
  std::optional<PixelFormat> textureFormat;
  std::optional<ExrPixelType> exrPixelType;
  std::string outputColorspace;
  int mipLevels = 1;
  NanPolicy nan = NanPolicy::Zero;
  NegativePolicy negative = NegativePolicy::Keep;  // a layout change must not alter data
  ResampleOptions resample;
  bool measureEnergy = true;  // fill the report's integrals (two passes over the maps)
};

struct ConvertReport {
  LoadedEnvMap input;  // the map as read (its texels as sanitised)
  EnvStorage outputStorage = EnvStorage::LatLong;
  int outputWidth = 0, outputHeight = 0;
  NonFiniteCounts bad;                            // in the input, before sanitising
  ChannelIntegral inputIntegral, outputIntegral;  // with measureEnergy, else zero
  std::vector<std::string> written;
  std::vector<std::string> warnings;
  double readSeconds = 0, resampleSeconds = 0, writeSeconds = 0;  // wall clock, for -v
};

// The output size for a layout when the user gives none: the same texel count as the input,
// rounded to the nearest power of two of the layout's size parameter (face edge; lat-long height).
int DefaultOutputSize(const EnvMap& input, Layout output);

ConvertReport ConvertFile(const ConvertSpec& spec);

}  // namespace probebake
