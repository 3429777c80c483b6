#include "formats/probe_file.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "formats/atomic_file.h"
#include "formats/byte_io.h"

namespace probebake {

std::string ProbeBinaryPath(const std::string& jsonPath) {
  const std::filesystem::path p(jsonPath);
  return (p.parent_path() / (p.stem().string() + ".bin")).string();
}

std::vector<std::string> WriteProbeFiles(const std::string& jsonPath, const ProbeFileContents& c) {
  const std::filesystem::path p(jsonPath);
  if (p.extension() != ".json") throw UsageError("cannot write '" + jsonPath + "': the probe file's name must end in .json");
  const std::string binPath = ProbeBinaryPath(jsonPath);
  AtomicFile jsonFile(jsonPath), binFile(binPath);

  using Json = nlohmann::json;
  auto vec = [](const Vec3& v) { return Json::array({v.x, v.y, v.z}); };
  Json j;
  j["format"] = "probebake-probes";
  j["format_version"] = kProbeFileFormatVersion;
  j["generator"] = std::string("probebake ") + PROBEBAKE_VERSION;
  j["coeffs"] = c.coeffs;
  j["convention"] = ShConventionName(c.convention);
  j["basis"] = "real SH, orthonormal, no Condon-Shortley phase, coefficient i = l(l+1)+m, polar axis +Z (probebake CONVENTIONS.md)";
  j["frame"] = "glTF: right-handed, +Y up";
  j["units"] = {{"length", "m"},
                {"coefficients", c.convention == ShConvention::Raw || c.convention == ShConvention::Three
                                     ? "radiance projection L_i = integral of L Y_i, L in nits (cd/m^2)"
                                     : std::string("the '") + ShConventionName(c.convention) + "' preset of the radiance projection"}};
  size_t total = 0, first = 0;
  Json sets = Json::array();
  for (size_t s = 0; s < c.sets.size(); ++s) {
    const ProbeSet& set = c.sets[s];
    Json js;
    js["name"] = set.name;
    js["first"] = first;
    js["count"] = set.Count();
    if (set.kind == ProbeSet::Kind::Grid) {
      js["kind"] = "grid";
      js["min"] = vec(set.min);
      js["max"] = vec(set.max);
      js["counts"] = set.counts;
      js["spacing"] = vec(set.Spacing());
      js["order"] = "i fastest, then j, then k";
    } else {
      js["kind"] = "points";
      js["points"] = Json::array();
      for (const Vec3& q : set.points) js["points"].push_back(vec(q));
    }
    sets.push_back(js);
    first += set.Count();
    total += set.Count();
  }
  j["sets"] = sets;
  j["probe_count"] = total;
  Json probes;
  probes["position"] = Json::array();
  probes["valid"] = Json::array();
  probes["relocated"] = Json::array();
  probes["filled"] = Json::array();
  probes["backface_fraction"] = Json::array();
  probes["noise"] = Json::array();
  probes["rays"] = Json::array();
  for (const auto& set : c.result->sets)
    for (const BakedProbe& b : set) {
      probes["position"].push_back(vec(b.position));
      probes["valid"].push_back(b.valid);
      probes["relocated"].push_back(b.relocated);
      probes["filled"].push_back(b.filled);
      probes["backface_fraction"].push_back(b.backFaceFraction);
      probes["noise"].push_back(b.noise);
      probes["rays"].push_back(b.rays);
    }
  j["probes"] = probes;
  j["settings"] = Json::parse(c.settingsJson);
  j["rays_cast"] = c.result->rays;
  j["noise_target_missed"] = c.result->missedNoiseTarget;
  if (c.maps) {
    j["maps"] = {{"file", std::filesystem::path(c.maps->file).filename().string()}, {"layout", c.maps->layout}, {"size", c.maps->size},
                 {"arrangement", c.maps->arrangement}, {"units", "radiance in nits"}};
  }
  if (!c.textures.empty()) {
    j["textures"] = Json::array();
    for (const ProbeTextureFile& t : c.textures)
      j["textures"].push_back({{"set", t.set}, {"coefficient", t.coefficient}, {"file", std::filesystem::path(t.path).filename().string()},
                               {"format", "KTX2 3D RGBA16F, texel (i, j, k) = probe (i, j, k), RGB = the coefficient, A = 1 if the probe is valid, else 0"}});
  }
  j["binary"] = {{"file", std::filesystem::path(binPath).filename().string()},
                 {"type", "float32"},
                 {"endianness", "little"},
                 {"layout", "probe-major, then coefficient, then RGB"},
                 {"shape", {total, c.coeffs, 3}},
                 {"bytes", total * size_t(c.coeffs) * 3 * 4}};

  {
    ByteWriter bin(binFile.TempPath());
    for (const auto& set : c.result->sets)
      for (const BakedProbe& b : set) {
        const ShCoeffs stored = ToConvention(b.sh, c.convention);
        for (int i = 0; i < c.coeffs; ++i)
          for (int ch = 0; ch < 3; ++ch) {
            const float v = float(stored.c[i][ch]);
            uint32_t u;
            std::memcpy(&u, &v, 4);
            bin.U32(u);
          }
      }
    bin.Finish();
  }
  {
    std::ofstream out(jsonFile.TempPath(), std::ios::binary);
    out << j.dump(1, ' ') << "\n";
    out.close();
    if (!out) throw Error("cannot write '" + jsonPath + "' (disk full?)");
  }
  binFile.Commit();
  jsonFile.Commit();
  return {jsonPath, binPath};
}

}  // namespace probebake
