#pragma once
// OpenEXR through the OpenEXR library (linked directly: cheap to start, the common path).
#include "probebake/formats/image_file.h"

namespace probebake {

DecodedImage ReadExr(const std::string& path);
void WriteExr(const std::string& path, const Image& image, const ImageWriteOptions& options);

}  // namespace probebake
