#include "probebake/formats/bake_description.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "probebake/core/error.h"
#include "probebake/formats/bake_limits.h"
#include "probebake/formats/env_map_file.h"

namespace probebake {
namespace {

using Json = nlohmann::json;

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}
  [[noreturn]] void Fail(const std::string& where, const std::string& why) const { throw Error("'" + path_ + "': " + where + ": " + why); }
  void OnlyKeys(const Json& j, const std::string& where, std::set<std::string> keys) const {
    if (!j.is_object()) Fail(where, "must be an object");
    for (const auto& [k, v] : j.items())
      if (!keys.count(k)) {
        std::string known;
        for (const std::string& x : keys) known += (known.empty() ? "" : ", ") + x;
        Fail(where, "unknown key '" + k + "' (known: " + known + ")");
      }
  }
  double Number(const Json& j, const std::string& where) const {
    if (!j.is_number()) Fail(where, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(where, "must be finite");
    return v;
  }
  double Number(const Json& j, const std::string& where, const SettingLimit& limit) const {
    const double v = Number(j, where);
    if (!WithinLimit(v, limit)) Fail(where, LimitText(limit));
    return v;
  }
  int Integer(const Json& j, const std::string& where, const SettingLimit& limit) const { return Integer(j, where, int(limit.lo), int(limit.hi)); }
  // A position in metres, inside limits::kCoordinate (Embree works in floats).
  Vec3 Position(const Json& j, const std::string& where) const {
    const Vec3 v = Vector(j, where);
    for (int a = 0; a < 3; ++a)
      if (!WithinLimit(v[a], limits::kCoordinate)) Fail(where, "coordinates must be between -1e18 and 1e18 (metres)");
    return v;
  }
  Vec3 Radiance(const Json& j, const std::string& where) const {
    const Vec3 v = Vector(j, where);
    for (int a = 0; a < 3; ++a)
      if (!WithinLimit(v[a], limits::kRadiance)) Fail(where, "each component " + LimitText(limits::kRadiance) + " (nits)");
    return v;
  }
  int Integer(const Json& j, const std::string& where, int lo, int hi) const {
    if (!j.is_number_integer()) Fail(where, "must be an integer");
    const long long v = j.get<long long>();
    if (v < lo || v > hi) Fail(where, "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    return int(v);
  }
  Vec3 Vector(const Json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) Fail(where, "must be an array of 3 numbers");
    return {Number(j[0], where), Number(j[1], where), Number(j[2], where)};
  }
  std::string String(const Json& j, const std::string& where) const {
    if (!j.is_string()) Fail(where, "must be a string");
    return j.get<std::string>();
  }
  std::string Path(const Json& j, const std::string& where) const {
    const std::filesystem::path p = String(j, where);
    return p.is_absolute() ? p.string() : (std::filesystem::path(path_).parent_path() / p).string();
  }

  ProbeSet Set(const Json& j, const std::string& where) const {
    OnlyKeys(j, where, {"name", "grid", "points"});
    ProbeSet s;
    if (j.contains("grid") == j.contains("points")) Fail(where, "needs exactly one of 'grid' and 'points'");
    if (j.contains("grid")) {
      const Json& g = j["grid"];
      const std::string gw = where + ".grid";
      OnlyKeys(g, gw, {"min", "max", "counts", "spacing", "adaptive"});
      if (!g.contains("min") || !g.contains("max")) Fail(gw, "needs 'min' and 'max'");
      const Vec3 lo = Position(g["min"], gw + ".min"), hi = Position(g["max"], gw + ".max");
      for (int a = 0; a < 3; ++a)
        if (hi[a] < lo[a]) Fail(gw, "'max' is below 'min' on axis " + std::string(1, "xyz"[a]));
      if (g.contains("counts") == g.contains("spacing")) Fail(gw, "needs exactly one of 'counts' and 'spacing'");
      if (g.contains("counts")) {
        const Json& c = g["counts"];
        if (!c.is_array() || c.size() != 3) Fail(gw + ".counts", "must be an array of 3 integers");
        s = ProbeSet::Grid(
            lo, hi,
            {Integer(c[0], gw + ".counts", 1, 1 << 20), Integer(c[1], gw + ".counts", 1, 1 << 20), Integer(c[2], gw + ".counts", 1, 1 << 20)});
      } else {
        const double spacing = Number(g["spacing"], gw + ".spacing");
        if (spacing <= 0) Fail(gw + ".spacing", "must be positive");
        for (int a = 0; a < 3; ++a)
          if ((hi[a] - lo[a]) / spacing > double(1 << 20)) Fail(gw + ".spacing", "gives more than 2^20 probes along an axis");
        s = ProbeSet::GridWithSpacing(lo, hi, spacing);
      }
      if (g.contains("adaptive")) Adaptive(g["adaptive"], gw + ".adaptive", s);
    } else {
      const Json& p = j["points"];
      if (!p.is_array() || p.empty()) Fail(where + ".points", "must be a non-empty array of [x, y, z]");
      std::vector<Vec3> pts;
      for (size_t k = 0; k < p.size(); ++k) pts.push_back(Position(p[k], where + ".points[" + std::to_string(k) + "]"));
      s = ProbeSet::Points(std::move(pts));
    }
    if (j.contains("name")) s.name = String(j["name"], where + ".name");
    return s;
  }

  // "adaptive": {"error": E, "min_spacing": S}: the grid is the coarse level of an adaptive set.
  void Adaptive(const Json& j, const std::string& where, ProbeSet& s) const {
    OnlyKeys(j, where, {"error", "min_spacing"});
    if (!j.contains("error")) Fail(where, "needs 'error' (the largest relative interpolation error, e.g. 0.05)");
    s.adaptiveError = Number(j["error"], where + ".error");
    if (!(s.adaptiveError > 0 && s.adaptiveError <= 10)) Fail(where + ".error", "must be above 0 and at most 10");
    if (j.contains("min_spacing")) {
      s.adaptiveMinSpacing = Number(j["min_spacing"], where + ".min_spacing");
      if (!(s.adaptiveMinSpacing > 0)) Fail(where + ".min_spacing", "must be positive");
    }
    for (int a = 0; a < 3; ++a)
      if (s.counts[a] < 2) Fail(where, "needs a grid of at least 2 probes along every axis (its cells are the coarse level)");
  }

  LightOverride Light(const Json& j, const std::string& where) const {
    OnlyKeys(j, where, {"falloff", "spot_falloff", "cookie", "contribution"});
    LightOverride o;
    if (j.contains("falloff")) {
      const std::string f = String(j["falloff"], where + ".falloff");
      o.settings.falloff = ParseDistanceFalloff(f);
      if (!o.settings.falloff) Fail(where + ".falloff", "'" + f + "' is not " + DistanceFalloffNames());
    }
    if (j.contains("spot_falloff")) {
      const Json& sf = j["spot_falloff"];
      if (sf.is_string() && sf.get<std::string>() == "gltf") {
        o.settings.spotFalloff = SpotFalloff::Gltf;
      } else if (sf.is_object()) {
        OnlyKeys(sf, where + ".spot_falloff", {"cosine_power"});
        if (!sf.contains("cosine_power")) Fail(where + ".spot_falloff", "needs 'cosine_power'");
        o.settings.spotFalloff = SpotFalloff::CosinePower;
        o.settings.cosinePower = Number(sf["cosine_power"], where + ".spot_falloff.cosine_power");
        if (o.settings.cosinePower < 0) Fail(where + ".spot_falloff.cosine_power", "must not be negative");
      } else {
        Fail(where + ".spot_falloff", "must be \"gltf\" or {\"cosine_power\": p}");
      }
    }
    if (j.contains("cookie")) o.cookiePath = Path(j["cookie"], where + ".cookie");
    if (j.contains("contribution")) {
      const std::string c = String(j["contribution"], where + ".contribution");
      if (c == "all") o.settings.contribution = LightContribution::All;
      else if (c == "indirect") o.settings.contribution = LightContribution::Indirect;
      else Fail(where + ".contribution", "'" + c + "' is not all or indirect");
    }
    return o;
  }

  BakeDescription Read() const {
    std::ifstream in(path_);
    if (!in) throw Error("cannot read '" + path_ + "': " + (std::filesystem::exists(path_) ? std::string(std::strerror(errno)) : "no such file"));
    Json j;
    try {
      j = Json::parse(in);
    } catch (const Json::exception& e) {  // parse errors, and out_of_range for numbers such as 1e999
      throw Error("cannot read '" + path_ + "': not valid JSON (" + std::string(e.what()) + ")");
    }
    OnlyKeys(j, "top level",
             {"probes", "environment", "ambient", "lights", "rays", "bounces", "coeffs", "coeffs_error", "window", "seed", "backface_threshold",
              "relocate", "convention", "noise_target", "max_rays", "cache_rays", "scene", "exclude", "double_sided"});
    BakeDescription d;
    if (j.contains("probes")) {
      if (!j["probes"].is_array()) Fail("probes", "must be an array of probe sets");
      for (size_t k = 0; k < j["probes"].size(); ++k) d.sets.push_back(Set(j["probes"][k], "probes[" + std::to_string(k) + "]"));
    }
    if (j.contains("environment")) {
      const Json& e = j["environment"];
      OnlyKeys(e, "environment", {"map", "layout", "intensity", "rotation", "color"});
      if (e.contains("map") == e.contains("color")) Fail("environment", "needs exactly one of 'map' and 'color'");
      if (e.contains("map")) d.environmentMap = Path(e["map"], "environment.map");
      if (e.contains("color")) d.environmentColor = Radiance(e["color"], "environment.color");
      if (e.contains("layout")) {
        d.environmentLayout = String(e["layout"], "environment.layout");
        if (!ParseEnvStorage(d.environmentLayout))
          Fail("environment.layout", "'" + d.environmentLayout + "' is not a layout (known: " + EnvStorageNames() + ")");
      }
      if (e.contains("intensity")) d.environmentIntensity = Number(e["intensity"], "environment.intensity", limits::kSkyIntensity);
      if (e.contains("rotation")) d.environmentRotation = Number(e["rotation"], "environment.rotation", limits::kSkyRotation);
    }
    if (j.contains("ambient")) d.ambient = Radiance(j["ambient"], "ambient");
    if (j.contains("lights")) {
      if (!j["lights"].is_object()) Fail("lights", "must be an object of light names");
      for (const auto& [name, v] : j["lights"].items()) d.lights[name] = Light(v, "lights." + name);
    }
    if (j.contains("rays")) d.probe.rays = Integer(j["rays"], "rays", limits::kRays);
    if (j.contains("bounces")) d.bounces = Integer(j["bounces"], "bounces", limits::kBounces);
    if (j.contains("coeffs")) {
      if (j["coeffs"] == "auto") {
        d.autoCoeffs = true;
        d.probe.coeffs = 16;
      } else if (!j["coeffs"].is_number_integer() || (j["coeffs"] != 9 && j["coeffs"] != 16)) {
        Fail("coeffs", "must be 9, 16 or \"auto\"");
      } else {
        d.probe.coeffs = j["coeffs"].get<int>();
      }
    }
    if (j.contains("coeffs_error")) {
      if (!d.autoCoeffs) Fail("coeffs_error", "is the target of \"coeffs\": \"auto\": give that too");
      d.coeffsError = Number(j["coeffs_error"], "coeffs_error");
      if (!(d.coeffsError > 0 && d.coeffsError <= 10)) Fail("coeffs_error", "must be above 0 and at most 10");
    }
    if (j.contains("window")) {
      const auto w = ParseShWindow(String(j["window"], "window"));
      if (!w) Fail("window", "must be none, hann, lanczos or auto");
      d.probe.window = *w;
    }
    if (j.contains("seed")) {
      if (!j["seed"].is_number_unsigned() || j["seed"].get<uint64_t>() > uint64_t(limits::kSeed.hi))
        Fail("seed", "must be an integer from 0 to 9.2e18");
      d.probe.seed = j["seed"].get<uint64_t>();
    }
    if (j.contains("backface_threshold")) {
      d.probe.backFaceThreshold = Number(j["backface_threshold"], "backface_threshold", limits::kBackfaceThreshold);
    }
    if (j.contains("noise_target")) {
      d.probe.noiseTarget = Number(j["noise_target"], "noise_target", limits::kNoiseTarget);
    }
    if (j.contains("scene")) {
      const Json& s = j["scene"];
      if (s.is_number_unsigned()) d.scene = std::to_string(s.get<uint64_t>());
      else if (s.is_string() && !s.get<std::string>().empty()) d.scene = s.get<std::string>();
      else Fail("scene", "must be a scene's index (0, 1, ...) or its name");
    }
    if (j.contains("exclude")) {
      const Json& e = j["exclude"];
      if (!e.is_array()) Fail("exclude", "must be an array of node or mesh names");
      for (const Json& name : e) {
        if (!name.is_string() || name.get<std::string>().empty()) Fail("exclude", "must be an array of node or mesh names (non-empty strings)");
        d.exclude.push_back(name.get<std::string>());
      }
    }
    if (j.contains("double_sided")) {
      if (!j["double_sided"].is_boolean()) Fail("double_sided", "must be true or false");
      d.doubleSided = j["double_sided"].get<bool>();
    }
    if (j.contains("max_rays")) d.probe.maxRays = Integer(j["max_rays"], "max_rays", limits::kMaxRays);
    if (j.contains("cache_rays")) d.probe.cacheRays = Integer(j["cache_rays"], "cache_rays", limits::kCacheRays);
    if (j.contains("relocate")) {
      if (!j["relocate"].is_boolean()) Fail("relocate", "must be true or false");
      d.probe.relocate = j["relocate"].get<bool>();
    }
    if (j.contains("convention")) {
      const auto c = ParseShConvention(String(j["convention"], "convention"));
      if (!c) Fail("convention", "must be one of " + ShConventionNames());
      d.convention = *c;
    }
    return d;
  }

 private:
  std::string path_;
};

}  // namespace

BakeDescription ReadBakeDescription(const std::string& path) {
  try {
    return Reader(path).Read();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // nlohmann's own, std::bad_alloc: never without the file's name
    throw Error("cannot read '" + path + "': " + e.what());
  }
}

}  // namespace probebake
