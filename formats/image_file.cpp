#include "probebake/formats/image_file.h"

#include <algorithm>
#include <filesystem>

#include "probebake/core/error.h"
#include "probebake/formats/exr_file.h"
#include "probebake/formats/oiio_bridge.h"

namespace probebake {
namespace {

struct Extension {
  const char* ext;
  ImageFormat format;
};
constexpr Extension kExtensions[] = {
    {".exr", ImageFormat::Exr},   {".hdr", ImageFormat::Hdr},   {".png", ImageFormat::Png},
    {".jpg", ImageFormat::Jpeg},  {".jpeg", ImageFormat::Jpeg}, {".tif", ImageFormat::Tiff},
    {".tiff", ImageFormat::Tiff}, {".ktx2", ImageFormat::Ktx2}, {".dds", ImageFormat::Dds},
};

}  // namespace

std::optional<ImageFormat> ImageFormatFromPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const auto& e : kExtensions)
    if (ext == e.ext) return e.format;
  return std::nullopt;
}

const char* ImageFormatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::Exr: return "OpenEXR";
    case ImageFormat::Hdr: return "Radiance HDR";
    case ImageFormat::Png: return "PNG";
    case ImageFormat::Jpeg: return "JPEG";
    case ImageFormat::Tiff: return "TIFF";
    case ImageFormat::Ktx2: return "KTX2";
    case ImageFormat::Dds: return "DDS";
  }
  return "?";
}

std::string KnownExtensions() {
  std::string s;
  for (const auto& e : kExtensions) s += (s.empty() ? "" : ", ") + std::string(e.ext);
  return s;
}

bool IsTextureFormat(ImageFormat format) { return format == ImageFormat::Ktx2 || format == ImageFormat::Dds; }

DecodedImage ReadImage(const std::string& path, const ImageReadOptions& options) {
  const auto format = ImageFormatFromPath(path);
  if (!format) throw Error("cannot read '" + path + "': unknown extension (known: " + KnownExtensions() + ")");
  PROBEBAKE_CHECK(!IsTextureFormat(*format), "internal: ReadImage called on a texture file '" + path + "'");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("cannot read '" + path + "': no such file");
  if (*format == ImageFormat::Exr) {
    if (!options.colorspace.empty() && options.colorspace != "linear" && options.colorspace != "scene_linear")
      throw Error("cannot read '" + path + "': OpenEXR holds linear values; --colorspace does not apply");
    return ReadExr(path);
  }
  DecodedImage out;
  const std::string why = OiioPlugin(path).read(path, options, out);
  if (!why.empty()) throw Error("cannot read '" + path + "': " + why);
  return out;
}

void WriteImage(const std::string& path, const Image& image, const ImageWriteOptions& options, std::optional<ImageFormat> format) {
  if (!format) format = ImageFormatFromPath(path);
  if (!format) throw Error("cannot write '" + path + "': unknown extension (known: " + KnownExtensions() + ")");
  PROBEBAKE_CHECK(!IsTextureFormat(*format), "internal: WriteImage called on a texture file '" + path + "'");
  if (*format == ImageFormat::Exr) return WriteExr(path, image, options);
  const std::string why = OiioPlugin(path).write(path, image, options);
  if (!why.empty()) throw Error("cannot write '" + path + "': " + why);
}

}  // namespace probebake
