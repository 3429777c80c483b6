#include "probebake/formats/probe_file.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/byte_io.h"

namespace probebake {

std::string ProbeBinaryPath(const std::string& jsonPath) {
  const std::filesystem::path p(jsonPath);
  return (p.parent_path() / (p.stem().string() + ".bin")).string();
}

namespace {

using Json = nlohmann::json;

// An adaptive set's entry (probebake-probes(5)): the indirection grid and what the placement did.
Json AdaptiveSetJson(const AdaptiveProbeSet& a) {
  auto vec = [](const Vec3& v) { return Json::array({v.x, v.y, v.z}); };
  Json j;
  j["kind"] = "adaptive";
  j["min"] = vec(a.min);
  j["max"] = vec(a.max);
  j["cells"] = a.cells;
  j["cell_size"] = vec(a.CellSize());
  j["max_level"] = a.maxLevel;
  j["subdivision"] = a.subdivision;
  j["indirection"] = a.IndirectionCells();
  j["cell_order"] = "i fastest, then j, then k";
  j["brick"] =
      "level 0: a coarse cell's 2 x 2 x 2 corners; level L >= 1: 4 x 4 x 4 probes, spacing cell_size / 3^L, over the aligned cube of edge "
      "cell_size / 3^(L-1) holding the indirection cell; i fastest, then j, then k";
  j["cell_level"] = a.level;
  Json firsts = Json::array();
  for (uint32_t f : a.first) firsts.push_back(f);
  j["cell_first"] = firsts;
  Json atLevel = Json::array();
  for (int l = 0; l <= a.maxLevel; ++l) atLevel.push_back(a.bricksAtLevel[l]);
  j["placement"] = {{"error_target", a.error},
                    {"error_measure", "RMS difference of irradiance over 14 normals relative to the mean, less 3x the noise both carry"},
                    {"worst_test_error", a.worstTestError},
                    {"bricks_at_level", atLevel},
                    {"untested_at_max_level", a.untestedAtMaxLevel},
                    {"probes_baked", a.baked},
                    {"test_probes", a.tests},
                    {"stitched", a.stitched},
                    {"refined", {{"partly_inside", a.refinedInvalid}, {"surface", a.refinedGeometry}, {"tests", a.refinedError}}},
                    {"rays_cast", a.rays}};
  return j;
}

}  // namespace

namespace {

Json Vec3Json(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

// "sets": each set's kind and shape, its first probe and count; `total` the probes of them all.
Json SetsJson(const ProbeFileContents& c, size_t& total) {
  size_t first = 0;
  total = 0;
  Json sets = Json::array();
  for (size_t s = 0; s < c.sets.size(); ++s) {
    const ProbeSet& set = c.sets[s];
    Json js;
    js["name"] = set.name;
    js["first"] = first;
    js["count"] = set.Count();
    if (const auto a = c.adaptive.find(s); a != c.adaptive.end()) {
      js["count"] = a->second->probes.size();
      js.update(AdaptiveSetJson(*a->second));
    } else if (set.kind == ProbeSet::Kind::Grid) {
      js["kind"] = "grid";
      js["min"] = Vec3Json(set.min);
      js["max"] = Vec3Json(set.max);
      js["counts"] = set.counts;
      js["spacing"] = Vec3Json(set.Spacing());
      js["order"] = "i fastest, then j, then k";
    } else {
      js["kind"] = "points";
      js["points"] = Json::array();
      for (const Vec3& q : set.points) js["points"].push_back(Vec3Json(q));
    }
    sets.push_back(js);
    first += js["count"].get<size_t>();
    total += js["count"].get<size_t>();
  }
  return sets;
}

// "probes": per probe, in file order, its position and what the bake found there.
Json ProbesJson(const ProbeBakeResult& result) {
  Json probes;
  probes["position"] = Json::array();
  probes["valid"] = Json::array();
  probes["relocated"] = Json::array();
  probes["filled"] = Json::array();
  probes["backface_fraction"] = Json::array();
  probes["noise"] = Json::array();
  probes["rays"] = Json::array();
  for (const auto& set : result.sets)
    for (const BakedProbe& b : set) {
      probes["position"].push_back(Vec3Json(b.position));
      probes["valid"].push_back(b.valid);
      probes["relocated"].push_back(b.relocated);
      probes["filled"].push_back(b.filled);
      probes["backface_fraction"].push_back(b.backFaceFraction);
      probes["noise"].push_back(b.noise);
      probes["rays"].push_back(b.rays);
    }
  return probes;
}

// The files beside the JSON: --store's maps, the --ktx2 textures and NAME.bin.
void DescribeFiles(const ProbeFileContents& c, const std::string& binPath, size_t total, Json& j) {
  if (c.maps) {
    j["maps"] = {{"file", std::filesystem::path(c.maps->file).filename().string()},
                 {"layout", c.maps->layout},
                 {"size", c.maps->size},
                 {"arrangement", c.maps->arrangement},
                 {"units", "radiance in nits"}};
  }
  if (!c.textures.empty()) {
    j["textures"] = Json::array();
    for (const ProbeTextureFile& t : c.textures)
      j["textures"].push_back(
          {{"set", t.set},
           {"coefficient", t.coefficient},
           {"file", std::filesystem::path(t.path).filename().string()},
           {"format", "KTX2 3D RGBA16F, texel (i, j, k) = probe (i, j, k), RGB = the coefficient, A = 1 if the probe is valid, else 0"}});
  }
  j["binary"] = {{"file", std::filesystem::path(binPath).filename().string()},
                 {"type", "float32"},
                 {"endianness", "little"},
                 {"layout", "probe-major, then coefficient, then RGB"},
                 {"shape", {total, c.coeffs, 3}},
                 {"bytes", total * size_t(c.coeffs) * 3 * 4}};
}

// NAME.bin: every probe's coefficients in the file's convention, float32 little-endian.
void WriteCoefficients(const std::string& path, const ProbeFileContents& c) {
  ByteWriter bin(path);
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

}  // namespace

std::vector<std::string> WriteProbeFiles(const std::string& jsonPath, const ProbeFileContents& c) {
  const std::filesystem::path p(jsonPath);
  if (p.extension() != ".json") throw UsageError("cannot write '" + jsonPath + "': the probe file's name must end in .json");
  const std::string binPath = ProbeBinaryPath(jsonPath);
  AtomicFile jsonFile(jsonPath), binFile(binPath);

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
  size_t total = 0;
  j["sets"] = SetsJson(c, total);
  j["probe_count"] = total;
  j["probes"] = ProbesJson(*c.result);
  j["settings"] = Json::parse(c.settingsJson);
  if (!c.coeffsAutoJson.empty()) j["coeffs_auto"] = Json::parse(c.coeffsAutoJson);
  j["rays_cast"] = c.result->rays;
  j["noise_target_missed"] = c.result->missedNoiseTarget;
  DescribeFiles(c, binPath, total, j);

  WriteCoefficients(binFile.TempPath(), c);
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
