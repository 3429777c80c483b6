#include "probebake/formats/exr_file.h"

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

#include <filesystem>
#include <mutex>
#include <thread>

#include "probebake/core/error.h"
#include "probebake/formats/input_limits.h"
#include "probebake/formats/file_bytes.h"
#include "probebake/formats/half_float.h"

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

// The most a chunk's bytes can expand by under each compression: deflate's 1032:1 (ZIP, ZIPS,
// and PXR24's 24-bit floats), RLE's 128-byte runs from 2 bytes, B44A's 3 bytes for a flat 4x4
// block of halves (32 bytes); PIZ and DWA stack entropy coding over zlib, bounded loosely.
double MostExpansion(exr_compression_t c) {
  switch (c) {
    case EXR_COMPRESSION_NONE: return 1.0;
    case EXR_COMPRESSION_RLE: return 64.0;
    case EXR_COMPRESSION_ZIPS:
    case EXR_COMPRESSION_ZIP: return 1032.0;
    case EXR_COMPRESSION_PXR24: return 1032.0 * 4.0 / 3.0;
    case EXR_COMPRESSION_B44:
    case EXR_COMPRESSION_B44A: return 32.0 / 3.0;
    default: return 1u << 20;  // PIZ, DWAA, DWAB
  }
}

// Checks a file with OpenEXR's C core before the C++ reader touches it, since that one allocates
// the chunk offset table and the frame buffer from the header alone: the data window against the
// texel cap, the chunk offset table against the file size, and each chunk of the image (level 0
// of a tiled file) for being present and no smaller than its compression allows. A zero-length
// chunk would otherwise decode as black without an error.
void CheckBeforeDecoding(const std::string& path) {
  std::string coreError;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.user_data = &coreError;
  init.error_handler_fn = [](exr_const_context_t ctxt, exr_result_t code, const char* msg) {
    void* user = nullptr;
    if (exr_get_user_data(ctxt, &user) == EXR_ERR_SUCCESS && user) {
      std::string& out = *static_cast<std::string*>(user);
      if (out.empty()) out = msg ? msg : exr_get_default_error_message(code);
    }
  };
  exr_context_t context = nullptr;
  auto fail = [&](const std::string& why) -> Error {
    if (context) exr_finish(&context);
    return Error("cannot read '" + path + "': " + why);
  };
  auto coreWhy = [&](exr_result_t code) { return coreError.empty() ? std::string(exr_get_default_error_message(code)) : coreError; };
  if (const exr_result_t r = exr_start_read(&context, path.c_str(), &init); r != EXR_ERR_SUCCESS) {
    context = nullptr;
    throw fail("not a readable OpenEXR file (" + coreWhy(r) + ")");
  }
  // The core reports some header damage (an attribute claiming 2 GB) and still opens the file.
  if (!coreError.empty()) throw fail("broken OpenEXR header (" + coreWhy(EXR_ERR_FILE_BAD_HEADER) + ")");
  exr_attr_box2i_t box;
  exr_storage_t storage;
  exr_compression_t compression;
  int32_t chunks = 0;
  if (exr_get_data_window(context, 0, &box) != EXR_ERR_SUCCESS || exr_get_storage(context, 0, &storage) != EXR_ERR_SUCCESS ||
      exr_get_compression(context, 0, &compression) != EXR_ERR_SUCCESS || exr_get_chunk_count(context, 0, &chunks) != EXR_ERR_SUCCESS)
    throw fail("broken OpenEXR header (" + coreWhy(EXR_ERR_FILE_BAD_HEADER) + ")");
  const int64_t w = int64_t(box.max.x) - box.min.x + 1, h = int64_t(box.max.y) - box.min.y + 1;
  if (w <= 0 || h <= 0) throw fail("empty data window");
  try {
    CheckPixelCount(path, uint64_t(w), uint64_t(h));
    // Each chunk has an 8-byte entry in the offset table and at least 8 bytes of its own header.
    std::error_code ec;
    const uintmax_t fileBytes = std::filesystem::file_size(path, ec);
    CheckFileHolds(path, ec ? 0 : uint64_t(fileBytes), 16.0L * chunks, "the chunk table of " + std::to_string(chunks) + " chunks");
  } catch (const Error&) {
    exr_finish(&context);
    throw;
  }
  if (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED) {
    exr_finish(&context);
    return;  // deep data: the C++ reader refuses it with its own message
  }
  auto checkChunk = [&](exr_result_t r, const exr_chunk_info_t& c, const std::string& where) {
    if (r != EXR_ERR_SUCCESS) throw fail(where + " is unreadable (" + coreWhy(r) + ")");
    if (c.packed_size == 0) throw fail(where + " is empty (zero bytes of pixel data)");
    if (double(c.packed_size) * MostExpansion(compression) < double(c.unpacked_size))
      throw fail(where + " holds " + std::to_string(c.packed_size) + " bytes, too few for the " + std::to_string(c.unpacked_size) +
                 " bytes it decodes to under its compression");
  };
  exr_chunk_info_t c;
  if (storage == EXR_STORAGE_SCANLINE) {
    int32_t lines = 1;
    exr_get_scanlines_per_chunk(context, 0, &lines);
    for (int64_t y = box.min.y; y <= box.max.y; y += std::max(1, lines))
      checkChunk(exr_read_scanline_chunk_info(context, 0, int(y), &c), c, "the chunk of scanline " + std::to_string(y));
  } else {
    uint32_t tx = 0, ty = 0;
    exr_tile_level_mode_t levelMode;
    exr_tile_round_mode_t round;
    if (exr_get_tile_descriptor(context, 0, &tx, &ty, &levelMode, &round) != EXR_ERR_SUCCESS || tx == 0 || ty == 0)
      throw fail("broken OpenEXR tile description");
    for (int64_t j = 0; j < (h + ty - 1) / ty; ++j)
      for (int64_t i = 0; i < (w + tx - 1) / tx; ++i)
        checkChunk(exr_read_tile_chunk_info(context, 0, int(i), int(j), 0, 0, &c), c, "tile (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  }
  exr_finish(&context);
}

}  // namespace

DecodedImage ReadExr(const std::string& path) {
  UseAllCoresOnce();
  try {
    CheckBeforeDecoding(path);
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i dw = header.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;  // checked above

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
      for (int c = 0; c < 4; ++c) fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), dw, xs, ys, 1, 1, c == 3 ? 1.0 : 0.0));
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
    char* base = type == Imf::HALF ? reinterpret_cast<char*>(halves.data()) : const_cast<char*>(reinterpret_cast<const char*>(data));
    for (int c = 0; c < channelCount; ++c) fb.insert(names[c], Imf::Slice(type, base + c * elem, xs, ys));
    file.setFrameBuffer(fb);
    file.writePixels(h);
  } catch (const std::exception& e) {
    throw Error("cannot write '" + path + "': " + e.what());
  }
}

}  // namespace probebake
