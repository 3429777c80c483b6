// The OpenImageIO + OpenColorIO plugin: everything that is not EXR, KTX2 or DDS. Built as a
// module and loaded on first use (formats/oiio_bridge.cpp), because linking OpenImageIO costs
// about 0.3 s and 130 MB at every process start (../shared/NOTES.md).
#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "probebake/core/error.h"
#include "probebake/formats/input_limits.h"
#include "probebake/formats/oiio_plugin_api.h"

namespace OCIO = OCIO_NAMESPACE;

namespace probebake {
namespace {

// OCIO 2.1 has no built-in configs (they came in 2.2): without $OCIO we build the smallest
// useful one in code. sRGB's to-reference transform is the IEC 61966-2-1 curve, exponent 2.4
// with offset 0.055 and its linear toe (OCIO's ExponentWithLinearTransform is exactly that).
OCIO::ConstConfigRcPtr BuiltInConfig() {
  OCIO::ConfigRcPtr config = OCIO::Config::Create();
  config->setName("probebake built-in");
  OCIO::ColorSpaceRcPtr linear = OCIO::ColorSpace::Create();
  linear->setName("linear");
  linear->setFamily("linear");
  linear->setDescription("Scene-linear Rec.709 / sRGB primaries");
  config->addColorSpace(linear);
  OCIO::ColorSpaceRcPtr srgb = OCIO::ColorSpace::Create();
  srgb->setName("sRGB");
  srgb->setDescription("sRGB transfer function, Rec.709 primaries");
  OCIO::ExponentWithLinearTransformRcPtr curve = OCIO::ExponentWithLinearTransform::Create();
  curve->setGamma({2.4, 2.4, 2.4, 1.0});
  curve->setOffset({0.055, 0.055, 0.055, 0.0});
  srgb->setTransform(curve, OCIO::COLORSPACE_DIR_TO_REFERENCE);
  config->addColorSpace(srgb);
  OCIO::ColorSpaceRcPtr raw = OCIO::ColorSpace::Create();
  raw->setName("raw");
  raw->setIsData(true);
  config->addColorSpace(raw);
  config->setRole(OCIO::ROLE_SCENE_LINEAR, "linear");
  config->setRole(OCIO::ROLE_DEFAULT, "linear");
  return config;
}

OCIO::ConstConfigRcPtr Config() {
  static OCIO::ConstConfigRcPtr config;
  static std::once_flag once;
  std::call_once(once, [] {
    const char* env = std::getenv("OCIO");
    config = (env && *env) ? OCIO::Config::CreateFromEnv() : BuiltInConfig();
  });
  return config;
}

std::string ColorSpaceNames(const OCIO::ConstConfigRcPtr& config) {
  std::string s;
  for (int i = 0; i < config->getNumColorSpaces(); ++i) s += (i ? ", " : "") + std::string(config->getColorSpaceNameByIndex(i));
  return s;
}

// Converts RGB in place (alpha untouched) between two colour spaces of the active config.
void ConvertColorSpace(Image& image, const std::string& from, const std::string& to) {
  if (from == to) return;
  const OCIO::ConstConfigRcPtr config = Config();
  for (const std::string& name : {from, to})
    if (!config->getColorSpace(name.c_str()))
      throw Error("unknown colour space '" + name + "' (the OCIO config has: " + ColorSpaceNames(config) + ")");
  const OCIO::ConstCPUProcessorRcPtr cpu = config->getProcessor(from.c_str(), to.c_str())->getDefaultCPUProcessor();
  OCIO::PackedImageDesc desc(image.Data(), image.Width(), image.Height(), 4);
  cpu->apply(desc);
}

// The colour space of 8/16-bit images when the user names none: "sRGB", or under a user's $OCIO
// config the first of the usual names for an sRGB texture space that it has.
std::string DefaultTextureSpace() {
  const OCIO::ConstConfigRcPtr config = Config();
  for (const char* name : {"sRGB", "srgb_texture", "sRGB - Texture", "Utility - sRGB - Texture", "srgb_tx", "sRGB Encoded Rec.709 (sRGB)"})
    if (config->getColorSpace(name)) return config->getColorSpace(name)->getName();
  if (const OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace("color_picking")) return cs->getName();
  throw Error("the OCIO config ($OCIO) has no sRGB texture colour space; name the file's with --colorspace (it has: " + ColorSpaceNames(config) +
              ")");
}

std::string SceneLinearName() {
  const OCIO::ConstConfigRcPtr config = Config();
  const OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
  return cs ? cs->getName() : "linear";
}

// Decoders below OpenImageIO print their own complaints on stderr (libpng's "libpng error: IDAT:
// CRC error", "libpng warning: ..."), beside the message OpenImageIO hands back. While any file is
// being decoded, stderr goes into a memory file instead (reference-counted: `sh` decodes several
// at once); a reader folds what was printed into its one-line message when OpenImageIO gives
// none, and when the last reader is done, whatever other threads printed meanwhile that is not
// libpng's goes on to the real stderr, so nothing of ours is lost.
class CapturedStderr {
 public:
  CapturedStderr() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (users_++ == 0) {
      std::fflush(stderr);
      sink_ = memfd_create("probebake-stderr", 0);
      saved_ = sink_ >= 0 ? dup(2) : -1;
      if (saved_ >= 0) dup2(sink_, 2);
    }
    start_ = sink_ >= 0 ? lseek(sink_, 0, SEEK_END) : 0;
  }
  ~CapturedStderr() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--users_ > 0 || sink_ < 0) return;
    std::fflush(stderr);
    const std::string printed = ReadSink(0);
    if (saved_ >= 0) {
      dup2(saved_, 2);
      close(saved_);
    }
    close(sink_);
    sink_ = saved_ = -1;
    std::string others;
    for (size_t at = 0; at < printed.size();) {
      const size_t end = std::min(printed.find('\n', at), printed.size());
      const std::string line = printed.substr(at, end - at);
      if (!line.empty() && line.rfind("libpng", 0) != 0) others += line + "\n";
      at = end + 1;
    }
    if (!others.empty() && write(2, others.data(), others.size()) < 0) {
    }  // best effort, as stderr always is
  }
  CapturedStderr(const CapturedStderr&) = delete;
  CapturedStderr& operator=(const CapturedStderr&) = delete;

  // What was printed since this reader started, on one (short) line.
  std::string Text() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::fflush(stderr);
    std::string text = ReadSink(start_);
    for (char& c : text)
      if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    if (text.size() > 300) text = text.substr(0, 300) + "...";
    return text;
  }

 private:
  static std::string ReadSink(off_t from) {
    std::string text;
    if (sink_ < 0) return text;
    char buf[4096];
    for (ssize_t n; (n = pread(sink_, buf, sizeof buf, from)) > 0; from += n) text.append(buf, size_t(n));
    return text;
  }
  static inline std::mutex mutex_;
  static inline int users_ = 0, sink_ = -1, saved_ = -1;
  off_t start_ = 0;
};

// The fewest bytes a file of this format could encode the claimed image in, so that a header
// claiming a huge image in a tiny file fails before anything is allocated. Radiance HDR: a
// run-length scanline (widths 8 to 32767) is 4 header bytes plus, per channel, 2 bytes for each
// run of up to 127 texels; other scanlines are flat, 4 bytes a texel. PNG: deflate expands by at
// most 1032:1, over rows of one filter byte and at least one bit a texel (1-bit grey or palette).
// Others: only the texel cap applies.
long double LeastEncodedBytes(const std::string& format, const OIIO::ImageSpec& spec) {
  const long double w = spec.width, h = spec.height;
  if (format == "hdr") {
    const long double runLength = 4 + 8 * std::ceil(w / 127);
    return h * ((spec.width >= 8 && spec.width <= 32767) ? std::min(4 * w, runLength) : 4 * w);
  }
  if (format == "png") return h * (1 + std::ceil(w / 8)) / 1032;  // 1 bit a texel, the least PNG stores
  return 0;
}

std::string Read(const std::string& path, const ImageReadOptions& options, DecodedImage& out) {
  // Limits fail with our full message; they come back as the reason without the file name.
  const std::string prefix = "cannot read '" + path + "': ";
  auto reason = [&](const Error& e) {
    const std::string what = e.what();
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
  };
  try {
    try {
      CheckPngChunks(path);  // before libpng, which allocates what a chunk claims
    } catch (const Error& e) {
      return reason(e);
    }
    CapturedStderr captured;
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
      std::string why = OIIO::geterror();
      const std::string printed = captured.Text();
      if (why.empty()) why = printed.empty() ? "cannot open" : printed;
      return why;
    }
    const OIIO::ImageSpec spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0) return "image has zero size";
    if (spec.nchannels <= 0) return "image has no channels";
    try {
      CheckPixelCount(path, uint64_t(spec.width), uint64_t(spec.height));
      std::error_code ec;
      const uintmax_t fileBytes = std::filesystem::file_size(path, ec);
      CheckFileHolds(path, ec ? 0 : uint64_t(fileBytes), LeastEncodedBytes(input->format_name(), spec),
                     "a " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " " + input->format_name() + " image");
    } catch (const Error& e) {
      return reason(e);
    }
    const int nc = spec.nchannels;
    std::vector<float> pixels(size_t(spec.width) * spec.height * nc);
    if (!input->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data())) {
      std::string why = input->geterror();
      const std::string printed = captured.Text();
      if (why.empty()) why = printed.empty() ? "cannot decode the pixels (truncated?)" : printed;
      return why;
    }
    out.image = Image(spec.width, spec.height);
    for (size_t t = 0; t < out.image.TexelCount(); ++t) {
      const float* p = &pixels[t * nc];
      float* q = out.image.Data() + 4 * t;
      if (nc >= 3) {
        q[0] = p[0];
        q[1] = p[1];
        q[2] = p[2];
        q[3] = nc >= 4 ? p[3] : 1.0f;
      } else {
        q[0] = q[1] = q[2] = p[0];
        q[3] = nc == 2 ? p[1] : 1.0f;
      }
    }
    const bool isFloat = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF ||
                         spec.format.basetype == OIIO::TypeDesc::DOUBLE;
    const std::string fileSpace = spec.get_string_attribute("oiio:ColorSpace");
    std::string from = options.colorspace;
    if (from.empty()) from = (isFloat || fileSpace == "Linear" || fileSpace == "linear") ? SceneLinearName() : DefaultTextureSpace();
    ConvertColorSpace(out.image, from, SceneLinearName());
    out.info.container = input->format_name();
    out.info.pixelType = spec.format.c_str();
    out.info.compression = spec.get_string_attribute("compression");
    out.info.colorspace = from;
    out.info.width = spec.width;
    out.info.height = spec.height;
    out.info.channels = nc;
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

// Writes the whole of `bytes` to `path`, checking every write and the close: OpenImageIO's PNG
// writer ignores failed writes (a full disk gave a truncated PNG and success).
std::string WriteWholeFile(const std::string& path, const std::vector<unsigned char>& bytes) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return std::strerror(errno);
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      std::string why = n < 0 ? std::strerror(errno) : "nothing written";
      close(fd);
      return why;
    }
    done += size_t(n);
  }
  if (close(fd) != 0) return std::strerror(errno);
  return "";
}

std::string Write(const std::string& path, const Image& image, const ImageWriteOptions& options) {
  try {
    // Encoded in memory where the writer can (PNG can), then written with every error checked.
    std::vector<unsigned char> encodedBytes;
    OIIO::Filesystem::IOVecOutput memory(encodedBytes);
    auto output = OIIO::ImageOutput::create(path);
    if (!output) return "no writer for this extension";
    const std::string format = output->format_name();
    const bool eightBit = format == "png" || format == "jpeg";
    const bool alpha = options.alpha && format != "jpeg" && format != "hdr";
    const int nc = alpha ? 4 : 3;
    Image encoded = image;
    const bool convert = eightBit && !options.preEncoded;
    if (convert) ConvertColorSpace(encoded, SceneLinearName(), options.colorspace.empty() ? DefaultTextureSpace() : options.colorspace);
    std::vector<float> pixels(encoded.TexelCount() * nc);
    for (size_t t = 0; t < encoded.TexelCount(); ++t)
      for (int c = 0; c < nc; ++c) pixels[t * nc + c] = encoded.Data()[4 * t + c];
    // RGBE holds no sign (OIIO's encoder turns a negative channel into a wrapped byte): clamp.
    if (format == "hdr")
      for (float& v : pixels) v = std::max(v, 0.0f);
    OIIO::ImageSpec spec(image.Width(), image.Height(), nc, eightBit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    if (alpha) spec.alpha_channel = 3;
    if (options.preEncoded) {
      // Bytes as they are: OIIO would otherwise divide the colour by alpha for PNG's unassociated
      // alpha, and a colour-space tag would invite a reader to convert them.
      spec.attribute("oiio:UnassociatedAlpha", 1);
    } else {
      spec.attribute("oiio:ColorSpace", eightBit ? "sRGB" : "Linear");
    }
    spec.attribute("Software", std::string("probebake ") + PROBEBAKE_VERSION);
    const bool inMemory = output->supports("ioproxy") && output->set_ioproxy(&memory);
    if (!output->open(path, spec)) return output->geterror();
    if (!output->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) return output->geterror();
    if (!output->close()) return output->geterror();
    return inMemory ? WriteWholeFile(path, encodedBytes) : "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

const OiioPluginApi kApi = {kOiioPluginAbiVersion, Read, Write};

}  // namespace
}  // namespace probebake

extern "C" const probebake::OiioPluginApi* probebake_oiio_plugin_api() { return &probebake::kApi; }
