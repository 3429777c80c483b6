#pragma once
// The interface between probebake and its OpenImageIO / OpenColorIO plugin. Both sides are
// built together by the same compiler, so C++ types cross the boundary; the version guards
// against a stale plugin found on the search path.
#include <string>

#include "probebake/formats/image_file.h"

namespace probebake {

inline constexpr unsigned kOiioPluginAbiVersion = 2;  // 2: ImageWriteOptions::preEncoded

struct OiioPluginApi {
  unsigned abiVersion;
  // Each returns "" on success, or the reason it failed (without the file name).
  std::string (*read)(const std::string& path, const ImageReadOptions& options, DecodedImage& out);
  std::string (*write)(const std::string& path, const Image& image, const ImageWriteOptions& options);
};

}  // namespace probebake

extern "C" const probebake::OiioPluginApi* probebake_oiio_plugin_api();
