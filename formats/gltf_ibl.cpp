#include "probebake/formats/gltf_ibl.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/image_file.h"
#include "probebake/image/rgbd.h"
#include "probebake/sh/convention.h"
#include "probebake/sh/projection.h"
#include "probebake/sphere/cube.h"

namespace probebake {
namespace {

// The face of the cube Babylon samples: its direction d holds the map's radiance from
// (−d.x, d.y, d.z). Mirroring x takes texel centres to texel centres, so this is a copy.
Image MirroredFace(const EnvMap& cube, int face, float scale) {
  const int n = cube.Width();
  Image out(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec3 d = CubeToDirection(CubeFace(face), (i + 0.5) / n, (j + 0.5) / n);
      const CubeAddress a = DirectionToCube({-d.x, d.y, d.z});
      const int si = std::clamp(int(a.s * n), 0, n - 1), sj = std::clamp(int(a.t * n), 0, n - 1);
      const float* src = cube.faces[int(a.face)].Texel(si, sj);
      float* dst = out.Texel(i, j);
      for (int c = 0; c < 3; ++c) dst[c] = src[c] * scale;
      dst[3] = 1.0f;
    }
  return out;
}

bool PowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

}  // namespace

GltfIblReport WriteGltfIbl(const std::string& path, const std::vector<EnvMap>& chain) {
  PROBEBAKE_CHECK(!chain.empty() && chain[0].layout == Layout::Cube, "internal: --gltf needs a cube chain");
  PROBEBAKE_CHECK(PowerOfTwo(chain[0].Width()), "'" + path + "': EXT_lights_image_based images must be powers of two");
  GltfIblReport report;
  float peak = 0.0f;
  for (const EnvMap& level : chain)
    for (const Image& face : level.faces)
      for (size_t t = 0; t < face.TexelCount(); ++t)
        for (int c = 0; c < 3; ++c) peak = std::max(peak, face.Data()[4 * t + c]);
  report.intensity = std::max(1.0, double(peak) / kRgbdMax);
  const float scale = float(1.0 / report.intensity);

  const std::filesystem::path p(path);
  std::vector<AtomicFile> files;
  nlohmann::json images = nlohmann::json::array(), specular = nlohmann::json::array();
  ImageWriteOptions png;
  png.alpha = true;
  png.preEncoded = true;
  for (size_t k = 0; k < chain.size(); ++k) {
    nlohmann::json level = nlohmann::json::array();
    for (int f = 0; f < 6; ++f) {
      const std::string name = p.stem().string() + "_specular_L" + std::to_string(k) + "_" + CubeFaceName(CubeFace(f)) + ".png";
      files.emplace_back((p.parent_path() / name).string());
      WriteImage(files.back().TempPath(), EncodeRgbdImage(MirroredFace(chain[k], f, scale)), png, ImageFormat::Png);
      level.push_back(images.size());
      images.push_back({{"uri", name}, {"mimeType", "image/png"}});
    }
    specular.push_back(level);
  }

  const ShCoeffs irradiance = ToConvention(ProjectEnvMap(chain[0], 9), ShConvention::ExtIbl);
  nlohmann::json coefficients = nlohmann::json::array();
  for (int i = 0; i < 9; ++i) coefficients.push_back({irradiance.c[i][0] * scale, irradiance.c[i][1] * scale, irradiance.c[i][2] * scale});

  nlohmann::json light = {
      {"name", p.stem().string()},        {"intensity", report.intensity},  // Babylon multiplies by it unconditionally: always written
      {"rotation", {0.0, 0.0, 0.0, 1.0}}, {"irradianceCoefficients", coefficients}, {"specularImageSize", chain[0].Width()},
      {"specularImages", specular}};
  nlohmann::json gltf = {{"asset", {{"version", "2.0"}, {"generator", std::string("probebake ") + PROBEBAKE_VERSION}}},
                         {"extensionsUsed", {"EXT_lights_image_based"}},
                         {"extensions", {{"EXT_lights_image_based", {{"lights", {light}}}}}},
                         {"images", images},
                         {"scene", 0},
                         {"scenes", {{{"name", p.stem().string()}, {"extensions", {{"EXT_lights_image_based", {{"light", 0}}}}}}}}};
  files.emplace_back(path);
  {
    std::ofstream out(files.back().TempPath());
    out << gltf.dump(1) << "\n";
    out.close();
    if (!out) throw Error("cannot write '" + path + "' (disk full?)");
  }
  for (AtomicFile& file : files) {
    file.Commit();
    report.written.push_back(file.FinalPath());
  }
  return report;
}

}  // namespace probebake
