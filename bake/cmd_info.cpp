// probebake info FILE: what a file holds, as probebake sees it: an environment map or texture,
// or a glTF scene (which the light probebake hands to probebake-bake, the one linking tinygltf).
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "bake/command.h"
#include "bake/enum_flags.h"
#include "bake/forward.h"
#include "probebake/core/error.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/formats/gltf_scene.h"
#include "probebake/image/sanitize.h"
#include "probebake/sphere/env_map.h"

namespace probebake::cli {
namespace {

struct InfoFlags {
  std::string input, from, colorspace, scene;
  CommonFlags common;
};

bool IsGltfPath(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".gltf" || ext == ".glb";
}

#ifndef PROBEBAKE_FORWARD_BAKE
// A probe grid over the bounds for a first bake: cells about an eighth of the longest side
// (at least 0.5 m), at least one probe along a flat axis; as --grid MIN:MAX:COUNTS.
std::string SuggestedGrid(const Vec3& lo, const Vec3& hi) {
  const Vec3 size = hi - lo;
  const double spacing = std::max({size.x, size.y, size.z, 4.0}) / 8.0;
  auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return std::string(text);
  };
  std::string counts;
  for (int c = 0; c < 3; ++c) counts += (c ? "," : "") + std::to_string(std::max(1, int(std::ceil(size[c] / spacing - 1e-9)) + 1));
  return number(lo.x) + "," + number(lo.y) + "," + number(lo.z) + ":" + number(hi.x) + "," + number(hi.y) + "," + number(hi.z) + ":" + counts;
}

#endif

int RunSceneInfo(const InfoFlags& f) {
#ifdef PROBEBAKE_FORWARD_BAKE
  (void)f;
  return RunInBaker();
#else
  const LoadedScene loaded = LoadGltfScene(f.input, f.scene);
  for (const std::string& w : loaded.warnings) Warn("info", w, f.common);
  const Scene& s = loaded.scene;
  Vec3 lo, hi;
  s.Bounds(lo, hi);
  size_t texels = 0, textureBytes = 0;
  for (const MaterialTexture& t : s.textures) {
    texels += size_t(t.width) * t.height;
    textureBytes += t.Bytes();
  }
  size_t lights[3] = {0, 0, 0};
  for (const Light& l : s.lights) ++lights[int(l.type)];
  const std::string grid = SuggestedGrid(lo, hi);
  if (f.common.json) {
    nlohmann::json j;
    j["file"] = f.input;
    j["bounds"] = {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}};
    j["triangles"] = s.PlacedTriangleCount();
    j["stored_triangles"] = s.TriangleCount();
    j["meshes"] = loaded.meshes;
    j["placements"] = loaded.placements;
    j["instances"] = s.instances.size();
    j["lights"] = {{"directional", lights[0]}, {"point", lights[1]}, {"spot", lights[2]}};
    j["materials"] = s.materials.size() - 1;  // without the loader's default material
    j["textures"] = {{"count", s.textures.size()}, {"texels", texels}, {"bytes", textureBytes}};
    j["extensions"] = nlohmann::json::object();
    for (const ExtensionUse& e : loaded.extensions) j["extensions"][e.name] = e.treatment;
    j["suggested_grid"] = grid;
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << "file:        " << f.input << "\n"
            << "bounds:      " << BoundsText(lo, hi) << "\n"
            << "triangles:   " << s.PlacedTriangleCount() << " placed (" << s.TriangleCount() << " stored)\n"
            << "meshes:      " << loaded.meshes << ", placed " << loaded.placements << " times (" << s.instances.size() << " Embree instances)\n"
            << "lights:      " << s.lights.size() << " (directional " << lights[0] << ", point " << lights[1] << ", spot " << lights[2] << ")\n"
            << "materials:   " << s.materials.size() - 1 << "\n"
            << "textures:    " << s.textures.size() << " read by the bake, " << texels << " texels, " << textureBytes / 1024 << " KiB\n";
  std::cout << "extensions:  " << (loaded.extensions.empty() ? "none" : "") << "\n";
  for (const ExtensionUse& e : loaded.extensions) std::cout << "  " << e.name << ": " << e.treatment << "\n";
  std::cout << "suggested:   --grid " << grid << "\n";
  return 0;
#endif
}

int RunInfo(const InfoFlags& f) {
  // Flags of the other kind of file are refused rather than ignored.
  if (IsGltfPath(f.input)) {
    for (const auto& [flag, value] : {std::pair{"--from", &f.from}, std::pair{"--colorspace", &f.colorspace}})
      if (!value->empty()) throw UsageError(std::string(flag) + " describes an image; '" + f.input + "' is a glTF scene");
    return RunSceneInfo(f);
  }
  if (!f.scene.empty()) throw UsageError("--scene chooses among a glTF file's scenes; '" + f.input + "' is not a glTF file (.gltf .glb)");
  const auto threadLimit = LimitThreads(f.common.threads);
  EnvReadOptions options;
  options.allowUnrecognised = true;
  options.colorspace = f.colorspace;
  options.from = OptionalLayoutFlag("--from", f.from);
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
  const std::string layout = m.recognised
                                 ? EnvStorageName(m.storage)
                                 : (m.map.Width() == m.map.Height() ? "unknown (square: mirrorball, angular or octahedral; give --from)" : "unknown");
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
            << "luminance:   min " << (std::isfinite(minY) ? minY : 0.0) << "  max " << (std::isfinite(maxY) ? maxY : 0.0) << "  mean " << meanY
            << (m.recognised ? " (over the sphere)" : "") << "\n"
            << "nan:         " << bad.nan << "\n"
            << "inf:         " << bad.inf << "\n"
            << "negative:    " << bad.negative << "\n";
  return 0;
}

}  // namespace

Command RegisterInfo(CLI::App& app) {
  auto flags = std::make_shared<InfoFlags>();
  CLI::App* sub = app.add_subcommand("info", "Describe an environment map, a texture file or a glTF scene");
  sub->add_option("file", flags->input, "The file to describe")->required();
  sub->add_option("--scene", flags->scene, "glTF only: which of the file's scenes, by index or name (default: the file's own)");
  sub->add_option("--from", flags->from, "Layout of a square image: mirrorball, angular or octahedral");
  sub->add_option("--colorspace", flags->colorspace, "Colour space of the texels, an OCIO name (default: sRGB for 8/16-bit, linear for float)");
  AddCommonFlags(*sub, flags->common, true);
  return {sub, [flags] { return RunInfo(*flags); }};
}

}  // namespace probebake::cli
