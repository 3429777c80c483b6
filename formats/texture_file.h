#pragma once
// Writing a texture to a file, the container chosen by the extension: the one entry point through
// which convert, capture, prefilter and probes write their single-file outputs.
//   .ktx2                    every level and face, 3-D textures too; the metadata as key/value
//                            data (formats/ktx2.h)
//   .dds                     every level and face; DDS has no place for the metadata (a job that
//                            needs it beside the file writes a sidecar; formats/dds.h)
//   .exr .hdr .png .jpg .tif a texture of one level and one face, as one image
//                            (formats/image_file.h); the metadata as EXR string attributes, the
//                            texture's pixel format unused (`image` says how texels are stored)
// Written to a temporary renamed into place (formats/atomic_file.h): into the open OutputBatch,
// if there is one.
#include <string>

#include "probebake/formats/image_file.h"
#include "probebake/formats/texture.h"

namespace probebake {

// A texture of one level and one face holding `image`, for the image containers.
Texture SingleImageTexture(Image image, std::map<std::string, std::string> metadata = {});

void WriteTextureFile(const std::string& path, const Texture& texture, const ImageWriteOptions& image = {});

}  // namespace probebake
