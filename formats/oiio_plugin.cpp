// The OpenImageIO + OpenColorIO plugin: everything that is not EXR, KTX2 or DDS. Built as a
// module and loaded on first use (formats/oiio_bridge.cpp), because linking OpenImageIO costs
// about 0.3 s and 130 MB at every process start (../shared/NOTES.md).
#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>

#include "core/error.h"
#include "formats/file_bytes.h"
#include "formats/oiio_plugin_api.h"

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
  throw Error("the OCIO config ($OCIO) has no sRGB texture colour space; name the file's with --colorspace (it has: " +
              ColorSpaceNames(config) + ")");
}

std::string SceneLinearName() {
  const OCIO::ConstConfigRcPtr config = Config();
  const OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
  return cs ? cs->getName() : "linear";
}

std::string Read(const std::string& path, const ImageReadOptions& options, DecodedImage& out) {
  try {
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
      std::string why = OIIO::geterror();
      return why.empty() ? "cannot open" : why;
    }
    const OIIO::ImageSpec spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0) return "image has zero size";
    CheckDecodedSize(path, uint64_t(spec.width), uint64_t(spec.height), 1);
    const int nc = spec.nchannels;
    std::vector<float> pixels(size_t(spec.width) * spec.height * nc);
    if (!input->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data())) {
      std::string why = input->geterror();
      return why.empty() ? "cannot decode the pixels (truncated?)" : why;
    }
    out.image = Image(spec.width, spec.height);
    for (size_t t = 0; t < out.image.TexelCount(); ++t) {
      const float* p = &pixels[t * nc];
      float* q = out.image.Data() + 4 * t;
      if (nc >= 3) { q[0] = p[0]; q[1] = p[1]; q[2] = p[2]; q[3] = nc >= 4 ? p[3] : 1.0f; }
      else { q[0] = q[1] = q[2] = p[0]; q[3] = nc == 2 ? p[1] : 1.0f; }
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

std::string Write(const std::string& path, const Image& image, const ImageWriteOptions& options) {
  try {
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
    if (!output->open(path, spec)) return output->geterror();
    if (!output->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) return output->geterror();
    if (!output->close()) return output->geterror();
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

const OiioPluginApi kApi = {kOiioPluginAbiVersion, Read, Write};

}  // namespace
}  // namespace probebake

extern "C" const probebake::OiioPluginApi* probebake_oiio_plugin_api() { return &probebake::kApi; }
