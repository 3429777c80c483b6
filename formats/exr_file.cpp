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
#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <climits>
#include <filesystem>
#include <optional>
#include <string_view>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "probebake/core/error.h"
#include "probebake/formats/input_limits.h"
#include "probebake/formats/file_bytes.h"
#include "probebake/formats/half_float.h"
#include "probebake/sphere/texel_loop.h"

namespace probebake {
namespace {

void UseAllCoresOnce() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency()))); });
}

const char* CompressionName(exr_compression_t c) {
  switch (c) {
    case EXR_COMPRESSION_NONE: return "none";
    case EXR_COMPRESSION_RLE: return "rle";
    case EXR_COMPRESSION_ZIPS: return "zips";
    case EXR_COMPRESSION_ZIP: return "zip";
    case EXR_COMPRESSION_PIZ: return "piz";
    case EXR_COMPRESSION_PXR24: return "pxr24";
    case EXR_COMPRESSION_B44: return "b44";
    case EXR_COMPRESSION_B44A: return "b44a";
    case EXR_COMPRESSION_DWAA: return "dwaa";
    case EXR_COMPRESSION_DWAB: return "dwab";
    default: return "unknown";
  }
}

const char* PixelTypeName(exr_pixel_type_t t) {
  switch (t) {
    case EXR_PIXEL_HALF: return "half";
    case EXR_PIXEL_FLOAT: return "float";
    case EXR_PIXEL_UINT: return "uint32";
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

// A file opened with OpenEXR's C core, closed on destruction. Its error handler keeps the first
// message the core reports (the chunks decode in parallel, hence the lock).
class CoreFile {
 public:
  explicit CoreFile(const std::string& path) : path_(path) {
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = &error_;
    init.error_handler_fn = [](exr_const_context_t ctxt, exr_result_t code, const char* msg) {
      void* user = nullptr;
      if (exr_get_user_data(ctxt, &user) != EXR_ERR_SUCCESS || !user) return;
      FirstError& error = *static_cast<FirstError*>(user);
      const std::lock_guard<std::mutex> lock(error.mutex);
      if (error.message.empty()) error.message = msg ? msg : exr_get_default_error_message(code);
    };
    if (const exr_result_t r = exr_start_read(&context_, path.c_str(), &init); r != EXR_ERR_SUCCESS) {
      context_ = nullptr;
      throw Fail("not a readable OpenEXR file (" + Why(r) + ")");
    }
  }
  CoreFile(const CoreFile&) = delete;
  CoreFile& operator=(const CoreFile&) = delete;
  ~CoreFile() {
    if (context_) exr_finish(&context_);
  }
  exr_const_context_t Context() const { return context_; }
  bool ReportedError() const {
    const std::lock_guard<std::mutex> lock(error_.mutex);
    return !error_.message.empty();
  }
  // The core's first message, or the generic one of `code`.
  std::string Why(exr_result_t code) const {
    const std::lock_guard<std::mutex> lock(error_.mutex);
    return error_.message.empty() ? std::string(exr_get_default_error_message(code)) : error_.message;
  }
  Error Fail(const std::string& why) const { return Error("cannot read '" + path_ + "': " + why); }

 private:
  struct FirstError {
    mutable std::mutex mutex;
    std::string message;
  };
  std::string path_;
  FirstError error_;
  exr_context_t context_ = nullptr;
};

// Checks a file with OpenEXR's C core before anything decodes it, since the C++ reader allocates
// the chunk offset table and the frame buffer from the header alone: the data window against the
// texel cap, the chunk offset table against the file size, and each chunk of the image (level 0
// of a tiled file) for being present and no smaller than its compression allows. A zero-length
// chunk would otherwise decode as black without an error. Returns the data window.
exr_attr_box2i_t CheckBeforeDecoding(const CoreFile& file, const std::string& path) {
  const exr_const_context_t context = file.Context();
  // The core reports some header damage (an attribute claiming 2 GB) and still opens the file.
  if (file.ReportedError()) throw file.Fail("broken OpenEXR header (" + file.Why(EXR_ERR_FILE_BAD_HEADER) + ")");
  exr_attr_box2i_t box;
  exr_storage_t storage;
  exr_compression_t compression;
  int32_t chunks = 0;
  if (exr_get_data_window(context, 0, &box) != EXR_ERR_SUCCESS || exr_get_storage(context, 0, &storage) != EXR_ERR_SUCCESS ||
      exr_get_compression(context, 0, &compression) != EXR_ERR_SUCCESS || exr_get_chunk_count(context, 0, &chunks) != EXR_ERR_SUCCESS)
    throw file.Fail("broken OpenEXR header (" + file.Why(EXR_ERR_FILE_BAD_HEADER) + ")");
  const int64_t w = int64_t(box.max.x) - box.min.x + 1, h = int64_t(box.max.y) - box.min.y + 1;
  if (w <= 0 || h <= 0) throw file.Fail("empty data window");
  CheckPixelCount(path, uint64_t(w), uint64_t(h));
  // Each chunk has an 8-byte entry in the offset table and at least 8 bytes of its own header.
  std::error_code ec;
  const uintmax_t fileBytes = std::filesystem::file_size(path, ec);
  CheckFileHolds(path, ec ? 0 : uint64_t(fileBytes), 16.0L * chunks, "the chunk table of " + std::to_string(chunks) + " chunks");
  if (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED) return box;  // deep data: the C++ reader refuses it with its own message
  auto checkChunk = [&](exr_result_t r, const exr_chunk_info_t& c, const std::string& where) {
    if (r != EXR_ERR_SUCCESS) throw file.Fail(where + " is unreadable (" + file.Why(r) + ")");
    if (c.packed_size == 0) throw file.Fail(where + " is empty (zero bytes of pixel data)");
    if (double(c.packed_size) * MostExpansion(compression) < double(c.unpacked_size))
      throw file.Fail(where + " holds " + std::to_string(c.packed_size) + " bytes, too few for the " + std::to_string(c.unpacked_size) +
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
      throw file.Fail("broken OpenEXR tile description");
    for (int64_t j = 0; j < (h + ty - 1) / ty; ++j)
      for (int64_t i = 0; i < (w + tx - 1) / tx; ++i)
        checkChunk(exr_read_tile_chunk_info(context, 0, int(i), int(j), 0, 0, &c), c, "tile (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  }
  return box;
}

// The pixel type of a file whose chunks the core's decoder takes straight into an RGBA float
// image: scanlines holding exactly R, G and B, all half or all float at full resolution, under no
// compression, RLE, ZIP(S), PIZ or PXR24 (the files probebake writes among them). Otherwise nothing,
// and the C++ reader takes the file: OpenEXR 3.1.5's core decodes no DWAA/DWAB, puts the channels
// of a half R, G, B, A file in the wrong places and garbles B44's float channels (all three
// checked against the C++ reader here), so only the kinds checked bit for bit against it go this way.
std::optional<exr_pixel_type_t> CoreDecodableRgb(exr_const_context_t context, int width) {
  exr_storage_t storage;
  exr_compression_t compression;
  const exr_attr_chlist_t* channels = nullptr;
  if (exr_get_storage(context, 0, &storage) != EXR_ERR_SUCCESS || storage != EXR_STORAGE_SCANLINE) return std::nullopt;
  if (exr_get_compression(context, 0, &compression) != EXR_ERR_SUCCESS) return std::nullopt;
  switch (compression) {
    case EXR_COMPRESSION_NONE:
    case EXR_COMPRESSION_RLE:
    case EXR_COMPRESSION_ZIPS:
    case EXR_COMPRESSION_ZIP:
    case EXR_COMPRESSION_PIZ:
    case EXR_COMPRESSION_PXR24: break;
    default: return std::nullopt;
  }
  if (exr_get_channels(context, 0, &channels) != EXR_ERR_SUCCESS || !channels || channels->num_channels != 3) return std::nullopt;
  if (int64_t(width) * 4 * sizeof(float) > INT32_MAX) return std::nullopt;  // the core's line stride is 32-bit
  static constexpr std::string_view kSorted[3] = {"B", "G", "R"};           // the channel list is sorted by name
  for (int c = 0; c < 3; ++c) {
    const exr_attr_chlist_entry_t& e = channels->entries[c];
    if (std::string_view(e.name.str, size_t(std::max(0, e.name.length))) != kSorted[c]) return std::nullopt;
    if (e.pixel_type != channels->entries[0].pixel_type || e.x_sampling != 1 || e.y_sampling != 1) return std::nullopt;
  }
  const exr_pixel_type_t type = channels->entries[0].pixel_type;
  if (type != EXR_PIXEL_HALF && type != EXR_PIXEL_FLOAT) return std::nullopt;
  return type;
}

// The core's decompression of a ZIP / ZIPS chunk, with libdeflate's inflate instead of zlib's
// (zlib's inflate and its checksum were half of reading a ZIP float EXR, more than cmft's whole
// conversion; libdeflate takes about a third of its time on these files): the zlib stream into a
// scratch buffer of the chunk's exact unpacked size, its checksum checked, then the byte
// predictor undone and the two halves interleaved as OpenEXR's undo_zip does. A chunk stored as is
// (packed size = unpacked size) never comes here: the core's own routine takes it.
exr_result_t InflateZipChunk(exr_decode_pipeline_t* decode) {
  struct Inflater {
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    std::vector<uint8_t> scratch;
    ~Inflater() { libdeflate_free_decompressor(d); }
  };
  thread_local Inflater inflater;
  if (!inflater.d) return EXR_ERR_OUT_OF_MEMORY;
  const size_t size = size_t(decode->chunk.unpacked_size);
  if (inflater.scratch.size() < size) inflater.scratch.resize(size);
  uint8_t* const t = inflater.scratch.data();
  size_t got = 0;
  if (libdeflate_zlib_decompress(inflater.d, decode->packed_buffer, size_t(decode->chunk.packed_size), t, size, &got) != LIBDEFLATE_SUCCESS ||
      got != size)
    return EXR_ERR_CORRUPT_CHUNK;
  if (size == 0) return EXR_ERR_SUCCESS;
  // One pass: byte k of the predicted stream is t[0] + Σ (t[m] − 128), modulo 256, and goes to
  // out[2k] in its first half (the even bytes), to out[2(k − half) + 1] in the second.
  uint8_t* out = static_cast<uint8_t*>(decode->unpacked_buffer);
  const size_t half = (size + 1) / 2;
  uint8_t value = t[0];
  out[0] = value;
  for (size_t k = 1; k < half; ++k) out[2 * k] = value = uint8_t(value + t[k] - 128);
  for (size_t k = half; k < size; ++k) out[2 * (k - half) + 1] = value = uint8_t(value + t[k] - 128);
  return EXR_ERR_SUCCESS;
}

// Decodes every scanline chunk of a CoreDecodableRgb file straight into `image` (RGBA float, A = 1)
// with the core's decoder, the chunks in parallel: no line buffer and no per-value conversion
// call, which the C++ reader makes for float channels.
void DecodeRgbaWithCore(const CoreFile& file, const exr_attr_box2i_t& box, Image& image) {
  const exr_const_context_t context = file.Context();
  const int w = image.Width(), h = image.Height();
  int32_t lines = 1, chunks = 0;
  if (exr_get_scanlines_per_chunk(context, 0, &lines) != EXR_ERR_SUCCESS || exr_get_chunk_count(context, 0, &chunks) != EXR_ERR_SUCCESS || lines < 1)
    throw file.Fail("broken OpenEXR header (" + file.Why(EXR_ERR_FILE_BAD_HEADER) + ")");
  chunks = int32_t(std::min<int64_t>(chunks, (int64_t(h) + lines - 1) / lines));
  exr_compression_t compression = EXR_COMPRESSION_NONE;
  exr_get_compression(context, 0, &compression);
  const bool zip = compression == EXR_COMPRESSION_ZIP || compression == EXR_COMPRESSION_ZIPS;
  const size_t lineBytes = size_t(w) * 4 * sizeof(float);
  uint8_t* const base = reinterpret_cast<uint8_t*>(image.Data());
  // (a chunk is a band of scanlines: one "row" of the loop each)
  ForEachMapRow(1, chunks, [&](int, int chunk) {
    const int y = box.min.y + chunk * lines;
    exr_chunk_info_t info;
    if (const exr_result_t r = exr_read_scanline_chunk_info(context, 0, y, &info); r != EXR_ERR_SUCCESS)
      throw file.Fail("the chunk of scanline " + std::to_string(y) + " is unreadable (" + file.Why(r) + ")");
    exr_decode_pipeline_t decoder{};  // all zero, as EXR_DECODE_PIPELINE_INITIALIZER ({0}, which clang warns names one field)
    struct Destroy {
      exr_const_context_t context;
      exr_decode_pipeline_t* decoder;
      ~Destroy() { exr_decoding_destroy(context, decoder); }
    };
    if (const exr_result_t r = exr_decoding_initialize(context, 0, &info, &decoder); r != EXR_ERR_SUCCESS)
      throw file.Fail("the chunk of scanline " + std::to_string(y) + " is unreadable (" + file.Why(r) + ")");
    const Destroy destroy{context, &decoder};
    const int firstRow = info.start_y - box.min.y;
    if (firstRow < 0 || info.height < 0 || firstRow + info.height > h)
      throw file.Fail("the chunk of scanline " + std::to_string(y) + " lies outside the image");
    for (int c = 0; c < decoder.channel_count; ++c) {
      exr_coding_channel_info_t& channel = decoder.channels[c];
      static constexpr std::string_view kNames[3] = {"R", "G", "B"};
      const auto k = std::find(std::begin(kNames), std::end(kNames), std::string_view(channel.channel_name)) - std::begin(kNames);
      if (k == 3) throw file.Fail("the chunk of scanline " + std::to_string(y) + " holds a channel the header does not list");
      channel.decode_to_ptr = base + size_t(firstRow) * lineBytes + size_t(k) * sizeof(float);
      channel.user_pixel_stride = 4 * sizeof(float);
      channel.user_line_stride = int32_t(lineBytes);
      channel.user_data_type = EXR_PIXEL_FLOAT;
      channel.user_bytes_per_element = sizeof(float);
    }
    exr_result_t r = exr_decoding_choose_default_routines(context, 0, &decoder);
    if (r == EXR_ERR_SUCCESS && zip && decoder.decompress_fn && info.packed_size > 0 && info.packed_size != info.unpacked_size)
      decoder.decompress_fn = &InflateZipChunk;
    if (r == EXR_ERR_SUCCESS) r = exr_decoding_run(context, 0, &decoder);
    if (r != EXR_ERR_SUCCESS) throw file.Fail("the chunk of scanline " + std::to_string(y) + " does not decode (" + file.Why(r) + ")");
    for (size_t t = size_t(firstRow) * w; t < size_t(firstRow + info.height) * w; ++t) image.Data()[4 * t + 3] = 1.0f;
  });
}

}  // namespace

DecodedImage ReadExr(const std::string& path) {
  UseAllCoresOnce();
  try {
    DecodedImage out;
    {
      const CoreFile core(path);
      const exr_attr_box2i_t box = CheckBeforeDecoding(core, path);
      const int w = box.max.x - box.min.x + 1, h = box.max.y - box.min.y + 1;  // checked above
      if (const auto type = CoreDecodableRgb(core.Context(), w)) {
        exr_compression_t compression = EXR_COMPRESSION_NONE;
        exr_get_compression(core.Context(), 0, &compression);
        out.info.container = "OpenEXR";
        out.info.compression = CompressionName(compression);
        out.info.colorspace = "linear";
        out.info.width = w;
        out.info.height = h;
        out.info.channels = 3;
        out.info.pixelType = PixelTypeName(*type);
        out.image = Image(w, h);
        DecodeRgbaWithCore(core, box, out.image);
        return out;
      }
    }
    // Anything else (DWA, tiled, subsampled, integer or luminance channels) through the C++ reader.
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i dw = header.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;  // checked above

    const Imf::ChannelList& channels = header.channels();
    auto has = [&](const char* name) { return channels.findChannel(name) != nullptr; };
    out.info.container = "OpenEXR";
    out.info.compression = CompressionName(exr_compression_t(header.compression()));
    out.info.colorspace = "linear";
    out.info.width = w;
    out.info.height = h;
    for (auto it = channels.begin(); it != channels.end(); ++it) ++out.info.channels;

    if (has("R") && has("G") && has("B")) {
      out.info.pixelType = PixelTypeName(exr_pixel_type_t(channels.findChannel("R")->type));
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
      out.info.pixelType = PixelTypeName(exr_pixel_type_t(channels.findChannel("Y")->type));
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
