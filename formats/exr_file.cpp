#include "formats/exr_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/openexr.h>

#include <mutex>
#include <thread>

#include "core/error.h"
#include "formats/file_bytes.h"
#include "formats/half_float.h"

namespace probebake {
namespace {

void UseAllCoresOnce() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency()))); });
}

const char* CompressionName(Imf::Compression c) {
  switch (c) {
    case Imf::NO_COMPRESSION: return "none";
    case Imf::RLE_COMPRESSION: return "rle";
    case Imf::ZIPS_COMPRESSION: return "zips";
    case Imf::ZIP_COMPRESSION: return "zip";
    case Imf::PIZ_COMPRESSION: return "piz";
    case Imf::PXR24_COMPRESSION: return "pxr24";
    case Imf::B44_COMPRESSION: return "b44";
    case Imf::B44A_COMPRESSION: return "b44a";
    case Imf::DWAA_COMPRESSION: return "dwaa";
    case Imf::DWAB_COMPRESSION: return "dwab";
    default: return "unknown";
  }
}

const char* PixelTypeName(Imf::PixelType t) {
  switch (t) {
    case Imf::HALF: return "half";
    case Imf::FLOAT: return "float";
    case Imf::UINT: return "uint32";
    default: return "unknown";
  }
}

// The C++ reader allocates the chunk offset table from the header's data window before we can
// look at it, so a hostile header is checked first with OpenEXR's C core, which parses only the
// header. A file the core cannot open is left to the C++ reader and its message.
void CheckDataWindowFitsInMemory(const std::string& path) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = [](exr_const_context_t, exr_result_t, const char*) {};  // no printing
  exr_context_t context = nullptr;
  if (exr_start_read(&context, path.c_str(), &init) != EXR_ERR_SUCCESS) return;
  exr_attr_box2i_t box;
  const bool ok = exr_get_data_window(context, 0, &box) == EXR_ERR_SUCCESS;
  exr_finish(&context);
  if (!ok) return;
  const int64_t w = int64_t(box.max.x) - box.min.x + 1, h = int64_t(box.max.y) - box.min.y + 1;
  if (w <= 0 || h <= 0) throw Error("cannot read '" + path + "': empty data window");
  CheckDecodedSize(path, uint64_t(w), uint64_t(h), 1);
}

}  // namespace

DecodedImage ReadExr(const std::string& path) {
  UseAllCoresOnce();
  try {
    CheckDataWindowFitsInMemory(path);
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i dw = header.dataWindow();
    const int64_t w64 = int64_t(dw.max.x) - dw.min.x + 1, h64 = int64_t(dw.max.y) - dw.min.y + 1;
    if (w64 <= 0 || h64 <= 0) throw Error("cannot read '" + path + "': empty data window");
    CheckDecodedSize(path, uint64_t(w64), uint64_t(h64), 1);
    const int w = int(w64), h = int(h64);

    const Imf::ChannelList& channels = header.channels();
    auto has = [&](const char* name) { return channels.findChannel(name) != nullptr; };
    DecodedImage out;
    out.info.container = "OpenEXR";
    out.info.compression = CompressionName(header.compression());
    out.info.colorspace = "linear";
    out.info.width = w;
    out.info.height = h;
    for (auto it = channels.begin(); it != channels.end(); ++it) ++out.info.channels;

    if (has("R") && has("G") && has("B")) {
      out.info.pixelType = PixelTypeName(channels.findChannel("R")->type);
      out.image = Image(w, h);
      Imf::FrameBuffer fb;
      const size_t xs = 4 * sizeof(float), ys = xs * size_t(w);
      char* base = reinterpret_cast<char*>(out.image.Data());
      const char* names[4] = {"R", "G", "B", "A"};
      for (int c = 0; c < 4; ++c)
        fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), dw, xs, ys, 1, 1, c == 3 ? 1.0 : 0.0));
      file.setFrameBuffer(fb);
      file.readPixels(dw.min.y, dw.max.y);
      return out;
    }
    if (has("Y")) {
      // Luminance (and luminance-chroma) images: let the RGBA interface reconstruct RGB.
      out.info.pixelType = PixelTypeName(channels.findChannel("Y")->type);
      Imf::RgbaInputFile rgbaFile(path.c_str());
      std::vector<Imf::Rgba> pixels(size_t(w) * h);
      rgbaFile.setFrameBuffer(pixels.data() - dw.min.x - size_t(dw.min.y) * w, 1, size_t(w));
      rgbaFile.readPixels(dw.min.y, dw.max.y);
      out.image = Image(w, h);
      for (size_t i = 0; i < pixels.size(); ++i) {
        float* t = out.image.Data() + 4 * i;
        t[0] = pixels[i].r;
        t[1] = pixels[i].g;
        t[2] = pixels[i].b;
        t[3] = pixels[i].a;
      }
      return out;
    }
    std::string list;
    for (auto it = channels.begin(); it != channels.end(); ++it) list += (list.empty() ? "" : ", ") + std::string(it.name());
    throw Error("cannot read '" + path + "': no R, G, B (or Y) channels; it has: " + (list.empty() ? "none" : list));
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("cannot read '" + path + "': " + e.what());
  }
}

void WriteExr(const std::string& path, const Image& image, const ImageWriteOptions& options) {
  UseAllCoresOnce();
  try {
    const int w = image.Width(), h = image.Height();
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    const Imf::PixelType type = options.exrPixelType == ExrPixelType::Half ? Imf::HALF : Imf::FLOAT;
    const int channelCount = options.alpha ? 4 : 3;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < channelCount; ++c) header.channels().insert(names[c], Imf::Channel(type));
    for (const auto& [key, value] : options.metadata) header.insert(key, Imf::StringAttribute(value));
    Imf::OutputFile file(path.c_str(), header);
    // OpenEXR converts pixel types on input only: a half file needs a half frame buffer.
    Imf::FrameBuffer fb;
    std::vector<Imath::half> halves;
    const float* data = image.Data();
    if (type == Imf::HALF) {
      halves.resize(image.TexelCount() * 4);
      static_assert(sizeof(Imath::half) == sizeof(uint16_t));
      FloatsToHalvesClamped(data, halves.size(), reinterpret_cast<uint16_t*>(halves.data()));
    }
    const size_t elem = type == Imf::HALF ? sizeof(Imath::half) : sizeof(float);
    const size_t xs = 4 * elem, ys = xs * size_t(w);
    char* base = type == Imf::HALF ? reinterpret_cast<char*>(halves.data())
                                   : const_cast<char*>(reinterpret_cast<const char*>(data));
    for (int c = 0; c < channelCount; ++c) fb.insert(names[c], Imf::Slice(type, base + c * elem, xs, ys));
    file.setFrameBuffer(fb);
    file.writePixels(h);
  } catch (const std::exception& e) {
    throw Error("cannot write '" + path + "': " + e.what());
  }
}

}  // namespace probebake
