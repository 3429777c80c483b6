#pragma once
// Reading and writing one 2-D image file, the format chosen by the extension:
//   .exr                     OpenEXR, linked directly (half / float, scanline / tiled, every
//                            compression OpenEXR 3.1 has, DWAA / DWAB included)
//   .hdr .png .jpg .jpeg .tif .tiff
//                            OpenImageIO + OpenColorIO in a plugin loaded on first use; 8/16-bit
//                            images are decoded to linear through OpenColorIO ($OCIO honoured,
//                            otherwise a built-in config with "linear" and "sRGB")
// KTX2 and DDS are textures, not images: see formats/texture_file.h.
#include <map>
#include <optional>
#include <string>

#include "probebake/image/image.h"

namespace probebake {

enum class ImageFormat : uint8_t { Exr, Hdr, Png, Jpeg, Tiff, Ktx2, Dds };

// By extension (case-insensitive); nullopt for an unknown one.
std::optional<ImageFormat> ImageFormatFromPath(const std::string& path);
const char* ImageFormatName(ImageFormat format);  // "OpenEXR", "Radiance HDR", ...
std::string KnownExtensions();                    // ".exr, .hdr, ..." for messages
bool IsTextureFormat(ImageFormat format);         // KTX2 and DDS

struct ImageFileInfo {
  std::string container;    // "OpenEXR", "PNG", ...
  std::string pixelType;    // "half", "float", "uint8", "uint16", or a texture format name
  std::string compression;  // where the container has one
  std::string colorspace;   // what the texels were decoded from
  int width = 0, height = 0;
  int channels = 0;           // in the file
  int levels = 1, faces = 1;  // for textures
};

struct DecodedImage {
  Image image;
  ImageFileInfo info;
};

struct ImageReadOptions {
  std::string colorspace;  // overrides the file's (8/16-bit default "sRGB", float "linear")
};

enum class ExrPixelType : uint8_t { Half, Float };

struct ImageWriteOptions {
  ExrPixelType exrPixelType = ExrPixelType::Half;
  bool alpha = false;      // write the alpha channel (disc layouts, atlases)
  std::string colorspace;  // encoding of 8-bit outputs (default "sRGB")
  // 8-bit outputs only: the texels already hold the bytes as b / 255, alpha unassociated (RGBD,
  // image/rgbd.h), and are written with no colour conversion and no colour-space tag.
  bool preEncoded = false;
  std::map<std::string, std::string> metadata;  // EXR string attributes
};

DecodedImage ReadImage(const std::string& path, const ImageReadOptions& options = {});
// Writes `path` directly; callers wrap it in an AtomicFile. `format` defaults to the extension.
void WriteImage(const std::string& path, const Image& image, const ImageWriteOptions& options, std::optional<ImageFormat> format = std::nullopt);

}  // namespace probebake
