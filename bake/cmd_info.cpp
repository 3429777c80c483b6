// probebake info FILE: what a file holds, as probebake sees it.
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

#include "bake/command.h"
#include "core/error.h"
#include "formats/env_map_file.h"
#include "image/sanitize.h"
#include "sphere/env_map.h"

namespace probebake::cli {
namespace {

struct InfoFlags {
  std::string input, from, colorspace;
  CommonFlags common;
};

int RunInfo(const InfoFlags& f) {
  const auto threadLimit = LimitThreads(f.common.threads);
  EnvReadOptions options;
  options.allowUnrecognised = true;
  options.colorspace = f.colorspace;
  if (!f.from.empty()) {
    options.from = ParseEnvStorage(f.from);
    if (!options.from) throw UsageError("--from " + f.from + ": unknown layout (known: " + EnvStorageNames() + ")");
  }
  const LoadedEnvMap m = ReadEnvMap(f.input, options);
  for (const std::string& w : m.warnings) Warn("info", w, f.common);

  NonFiniteCounts bad;
  double minY = INFINITY, maxY = -INFINITY, weightedY = 0.0, totalOmega = 0.0;
  const SolidAngleTable omega(m.map.layout, m.map.Width(), m.map.Height());
  for (int face = 0; face < m.map.FaceCount(); ++face) {
    const Image& image = m.map.faces[face];
    const NonFiniteCounts c = CountBadTexels(image);
    bad.nan += c.nan;
    bad.inf += c.inf;
    bad.negative += c.negative;
    for (int j = 0; j < image.Height(); ++j)
      for (int i = 0; i < image.Width(); ++i) {
        if (m.recognised && !TexelInDomain(m.map.layout, image.Width(), image.Height(), i, j)) continue;
        const double y = Luminance(image.Texel(i, j));
        if (!std::isfinite(y)) continue;
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
        // The mean radiance over the sphere, ∫ Y dω / 4π; a plain texel mean for an unknown layout.
        const double w = m.recognised ? omega.At(face, i, j) : 1.0;
        weightedY += w * y;
        totalOmega += w;
      }
  }
  const double meanY = totalOmega > 0 ? weightedY / totalOmega : 0.0;
  const std::string layout = m.recognised ? EnvStorageName(m.storage)
                                          : (m.map.Width() == m.map.Height() ? "unknown (square: mirrorball, angular or octahedral; give --from)"
                                                                             : "unknown");
  if (f.common.json) {
    nlohmann::json j;
    j["file"] = f.input;
    j["files"] = m.files;
    j["container"] = m.info.container;
    j["layout"] = m.recognised ? EnvStorageName(m.storage) : "unknown";
    j["width"] = m.info.width;
    j["height"] = m.info.height;
    j["face_size"] = {m.map.Width(), m.map.Height()};
    j["faces"] = m.info.faces;
    j["levels"] = m.info.levels;
    j["channels"] = m.info.channels;
    j["pixel_type"] = m.info.pixelType;
    j["compression"] = m.info.compression;
    j["colorspace"] = m.info.colorspace;
    j["luminance"] = {{"min", std::isfinite(minY) ? minY : 0.0}, {"max", std::isfinite(maxY) ? maxY : 0.0}, {"mean", meanY}};
    j["nan"] = bad.nan;
    j["inf"] = bad.inf;
    j["negative"] = bad.negative;
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << "file:        " << f.input << "\n"
            << "container:   " << m.info.container << "\n"
            << "layout:      " << layout << "\n"
            << "size:        " << m.info.width << "x" << m.info.height;
  if (m.map.layout == Layout::Cube) std::cout << " (faces " << m.map.Width() << "x" << m.map.Height() << ")";
  std::cout << "\n"
            << "faces:       " << m.info.faces << "\n"
            << "levels:      " << m.info.levels << "\n"
            << "channels:    " << m.info.channels << "\n"
            << "pixel type:  " << m.info.pixelType << "\n";
  if (!m.info.compression.empty()) std::cout << "compression: " << m.info.compression << "\n";
  std::cout << "colorspace:  " << m.info.colorspace << "\n"
            << "luminance:   min " << (std::isfinite(minY) ? minY : 0.0) << "  max " << (std::isfinite(maxY) ? maxY : 0.0)
            << "  mean " << meanY << (m.recognised ? " (over the sphere)" : "") << "\n"
            << "nan:         " << bad.nan << "\n"
            << "inf:         " << bad.inf << "\n"
            << "negative:    " << bad.negative << "\n";
  return 0;
}

}  // namespace

Command RegisterInfo(CLI::App& app) {
  auto flags = std::make_shared<InfoFlags>();
  CLI::App* sub = app.add_subcommand("info", "Describe an environment map or texture file");
  sub->add_option("file", flags->input, "The file to describe")->required();
  sub->add_option("--from", flags->from, "Layout of a square image: mirrorball, angular or octahedral");
  sub->add_option("--colorspace", flags->colorspace, "Colour space of the texels, an OCIO name (default: sRGB for 8/16-bit, linear for float)");
  AddCommonFlags(*sub, flags->common, true);
  return {sub, [flags] { return RunInfo(*flags); }};
}

}  // namespace probebake::cli
