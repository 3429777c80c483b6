#include "probebake/formats/texture_file.h"

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/dds.h"
#include "probebake/formats/ktx2.h"

namespace probebake {

Texture SingleImageTexture(Image image, std::map<std::string, std::string> metadata) {
  Texture t;
  t.width = image.Width();
  t.height = image.Height();
  t.metadata = std::move(metadata);
  t.levels.emplace_back().push_back(std::move(image));
  return t;
}

void WriteTextureFile(const std::string& path, const Texture& texture, const ImageWriteOptions& image) {
  const auto format = ImageFormatFromPath(path);
  if (!format) throw Error("cannot write '" + path + "': unknown extension (known: " + KnownExtensions() + ")");
  if (!IsTextureFormat(*format) && (texture.LevelCount() != 1 || texture.levels[0].size() != 1 || texture.depth > 0))
    throw Error("cannot write '" + path + "': an image file holds one 2-D image, not a texture of " + std::to_string(texture.LevelCount()) +
                " levels and " + std::to_string(texture.levels.empty() ? 0 : texture.levels[0].size()) + " faces or slices; use .ktx2 or .dds");
  AtomicFile file(path);
  if (*format == ImageFormat::Ktx2) {
    WriteKtx2(file.TempPath(), texture);
  } else if (*format == ImageFormat::Dds) {
    WriteDds(file.TempPath(), texture);
  } else {
    ImageWriteOptions options = image;
    options.metadata = texture.metadata;
    WriteImage(file.TempPath(), texture.levels[0][0], options, format);
  }
  file.Commit();
}

}  // namespace probebake
