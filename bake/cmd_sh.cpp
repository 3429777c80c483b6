// probebake sh FILE...: spherical-harmonic coefficients of environment maps, many per run.
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include <unistd.h>

#include "bake/command.h"
#include "bake/enum_flags.h"
#include "bake/shard_flag.h"
#include "bake/text_output.h"
#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/part_file.h"
#include "bake/jobs/sh_job.h"

namespace probebake::cli {
namespace {

struct ShFlags {
  std::vector<std::string> inputs;
  std::string output, window = "none", convention = "raw", rotate, reconstruct, reconstructLayout, from, colorspace, nan = "zero", shard;
  int coeffs = 9, reconstructSize = 0;
  bool irradiance = false;
  CommonFlags common;
};

// FILE, @LIST (one path per line) or - (paths on stdin), in order.
std::vector<std::string> ExpandInputs(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  auto readList = [&](std::istream& in, const std::string& what) {
    std::string line;
    while (std::getline(in, line)) {
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
      if (!line.empty() && line[0] != '#') files.push_back(line);
    }
    if (in.bad()) throw Error("cannot read the list " + what);
  };
  for (const std::string& a : args) {
    if (a == "-") {
      readList(std::cin, "on stdin");
    } else if (a.size() > 1 && a[0] == '@') {
      std::ifstream list(a.substr(1));
      if (!list) throw Error("cannot read the list '" + a.substr(1) + "': " + std::strerror(errno));
      readList(list, "'" + a.substr(1) + "'");
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) throw UsageError("no input files");
  for (const std::string& a : args)
    if (a.size() > 1 && a[0] == '@') ProtectInput(a.substr(1));  // no output may replace a list or an input
  for (const std::string& file : files) ProtectInput(file);
  return files;
}

Mat3 ParseRotation(const std::string& text) {
  double angle[3] = {0, 0, 0};
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) throw UsageError("--rotate " + text + ": give yaw[,pitch[,roll]] in degrees");
    try {
      size_t used = 0;
      angle[n] = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(angle[n])) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw UsageError("--rotate " + text + ": '" + part + "' is not a number of degrees");
    }
    ++n;
  }
  if (n == 0) throw UsageError("--rotate needs yaw[,pitch[,roll]] in degrees");
  return RotationFromYawPitchRoll(angle[0], angle[1], angle[2]);
}

// The reconstruction path of one input: `{}` stands for the input's name without extension.
std::string ReconstructPath(const std::string& pattern, const std::string& input) {
  const size_t at = pattern.find("{}");
  if (at == std::string::npos) return pattern;
  return pattern.substr(0, at) + std::filesystem::path(input).stem().string() + pattern.substr(at + 2);
}

std::string FormatText(const ShFileResult& r, const ShSpec& spec) {
  std::ostringstream s;
  s.precision(9);
  s << r.file << ": " << spec.coeffs << " coefficients, convention " << ShConventionName(spec.convention) << (spec.irradiance ? ", irradiance" : "")
    << ", window " << ShWindowName(spec.window);
  if (spec.window == ShWindow::Auto) s << " (" << r.window.chosen << ")";
  if (spec.window != ShWindow::None) {
    char kept[32];
    std::snprintf(kept, sizeof kept, "%.1f%%", 100.0 * r.window.peakKept);
    s << ", peak kept " << kept;
  }
  s << ", minimum " << r.window.after.minimum << "\n";
  for (int i = 0; i < spec.coeffs; ++i) {
    const int l = ShBandOf(i), m = i - l * (l + 1);
    s << "  " << i << " (" << l << "," << m << ")  " << r.stored.c[i][0] << " " << r.stored.c[i][1] << " " << r.stored.c[i][2] << "\n";
  }
  if (spec.convention == ShConvention::Unity && spec.coeffs >= 9) {
    static const char* names[7] = {"unity_SHAr", "unity_SHAg", "unity_SHAb", "unity_SHBr", "unity_SHBg", "unity_SHBb", "unity_SHC"};
    const auto p = UnityPackedConstants(r.stored);
    for (int k = 0; k < 7; ++k) s << "  " << names[k] << " " << p[k][0] << " " << p[k][1] << " " << p[k][2] << " " << p[k][3] << "\n";
  }
  return s.str();
}

std::string FormatJson(const ShFileResult& r, const ShSpec& spec) {
  nlohmann::json j;
  j["file"] = r.file;
  j["coeffs"] = spec.coeffs;
  j["convention"] = ShConventionName(spec.convention);
  j["irradiance"] = spec.irradiance;
  j["window"] = ShWindowName(spec.window);
  j["window_chosen"] = r.window.chosen;
  j["band_factors"] = std::vector<double>(r.window.bandFactor.begin(), r.window.bandFactor.begin() + ShBandCount(spec.coeffs));
  j["peak_kept"] = r.window.peakKept;
  j["minimum"] = r.window.after.minimum;
  j["minimum_unwindowed"] = r.window.before.minimum;
  j["peak"] = r.window.after.peak;
  auto clean = [](double v) { return v == 0.0 ? 0.0 : v; };  // no "-0.0"
  for (int i = 0; i < spec.coeffs; ++i) j["sh"].push_back({clean(r.stored.c[i][0]), clean(r.stored.c[i][1]), clean(r.stored.c[i][2])});
  if (spec.convention == ShConvention::Unity && spec.coeffs >= 9) {
    static const char* names[7] = {"unity_SHAr", "unity_SHAg", "unity_SHAb", "unity_SHBr", "unity_SHBg", "unity_SHBb", "unity_SHC"};
    const auto p = UnityPackedConstants(r.stored);
    for (int k = 0; k < 7; ++k) j["unity_packed"][names[k]] = p[k];
  }
  if (!r.written.empty()) j["reconstruction"] = r.written;
  j["nan"] = r.bad.nan;
  j["inf"] = r.bad.inf;
  j["negative"] = r.bad.negative;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// The identity of a batch for its part files: everything that shapes what is printed, and the
// inputs in order. Threads, -q and -v change nothing printed, so shards may differ in them.
uint64_t BatchId(const ShFlags& f, const std::vector<std::string>& files) {
  std::ostringstream s;
  s << "sh\n"
    << f.coeffs << "\n"
    << f.window << "\n"
    << f.convention << "\n"
    << f.irradiance << "\n"
    << f.rotate << "\n"
    << f.reconstruct << "\n"
    << f.reconstructLayout << "\n"
    << f.reconstructSize << "\n"
    << f.from << "\n"
    << f.colorspace << "\n"
    << f.nan << "\n"
    << f.common.json << "\n";
  for (const std::string& file : files) s << file.size() << ":" << file << "\n";
  return Fnv1a64(s.str());
}

int RunSh(const ShFlags& f) {
  const auto threadLimit = LimitThreads(f.common.threads);
  ShSpec spec;
  spec.coeffs = CoeffsFlag(f.coeffs, {4, 9, 16});
  spec.window = WindowFlag(f.window);
  spec.convention = ConventionFlag(f.convention);
  spec.irradiance = f.irradiance;
  if (!f.rotate.empty()) spec.rotation = ParseRotation(f.rotate);
  spec.nan = NanFlag(f.nan);
  spec.read.from = OptionalLayoutFlag("--from", f.from);
  spec.read.colorspace = f.colorspace;
  spec.reconstructStorage = OptionalLayoutFlag("--reconstruct-layout", f.reconstructLayout);
  spec.reconstructSize = f.reconstructSize;

  const Shard shard = f.shard.empty() ? Shard{} : ParseShard(f.shard);
  const std::vector<std::string> files = ExpandInputs(f.inputs);
  std::vector<size_t> chosen;  // the inputs this process projects, in order
  for (size_t k = 0; k < files.size(); ++k)
    if (shard.Holds(k)) chosen.push_back(k);
  if (!f.reconstruct.empty() && files.size() > 1 && f.reconstruct.find("{}") == std::string::npos)
    throw UsageError("--reconstruct " + f.reconstruct + ": with several inputs the name needs {} (the input's name), e.g. {}_sh.exr");

  // Results go to stdout (or -o) in input order as soon as every earlier file is done.
  TextOutput output(f.output);
  std::ostream& out = output.Stream();
  if (!f.shard.empty()) out << PartHeaderLine({"sh", BatchId(f, files), shard.index, shard.count, files.size(), ""});
  std::vector<std::optional<std::string>> ready(chosen.size());
  size_t nextToPrint = 0;
  std::mutex printing;
  std::atomic<size_t> failed{0};
  size_t done = 0;
  // Progress for a person watching a long batch: only on a terminal, so scripts see clean stderr.
  const bool progress = !f.common.quiet && chosen.size() > 1 && isatty(STDERR_FILENO);
  tbb::parallel_for(size_t(0), chosen.size(), [&](size_t c) {
    const size_t k = chosen[c];
    std::string text, errors;
    try {
      ShSpec one = spec;
      if (!f.reconstruct.empty()) one.reconstructPath = ReconstructPath(f.reconstruct, files[k]);
      const ShFileResult r = ProjectShFile(files[k], one);
      if (!f.common.quiet)
        for (const std::string& w : r.warnings) errors += "probebake sh: warning: " + w + "\n";
      text = f.common.json ? FormatJson(r, spec) : FormatText(r, spec);
      if (!f.shard.empty()) text = PartItemLine({k, files[k], text, std::nullopt});
    } catch (const std::exception& e) {
      errors += "probebake sh: error: " + NameOutputsNotTemporaries(e.what()) + "\n";
      ++failed;
    }
    std::lock_guard<std::mutex> lock(printing);
    if (progress) std::cerr << "\r\033[K";
    if (!errors.empty()) std::cerr << errors;
    if (progress) std::cerr << "probebake sh: " << ++done << " of " << chosen.size() << " files";
    std::cerr << std::flush;
    ready[c] = std::move(text);
    while (nextToPrint < chosen.size() && ready[nextToPrint]) {
      out << *ready[nextToPrint];
      std::string().swap(*ready[nextToPrint]);  // printed: stays marked done, text dropped
      ++nextToPrint;
    }
    out.flush();
  });
  if (progress) std::cerr << "\n";
  WarnHalfClamps("sh", f.common);
  output.Commit();
  if (failed > 0) {
    // One file's error is already its one line; a batch also says how many failed.
    if (chosen.size() > 1) std::cerr << "probebake sh: " << failed << " of " << chosen.size() << " files failed\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command RegisterSh(CLI::App& app) {
  auto flags = std::make_shared<ShFlags>();
  CLI::App* sub = app.add_subcommand("sh", "Project environment maps to spherical harmonics (many files per run)");
  sub->add_option("input", flags->inputs, "Maps to project; @LIST reads paths from a file, - from stdin")->required();
  sub->add_option("--coeffs", flags->coeffs, "Coefficients: 4, 9 or 16 (bands l <= 1, 2, 3)")->capture_default_str();
  sub->add_option("--window", flags->window, "Window against ringing: none, hann, lanczos, auto")->capture_default_str();
  sub->add_flag("--irradiance", flags->irradiance,
                "Window against negative irradiance, print irradiance coefficients for raw, reconstruct irradiance");
  sub->add_option("--convention", flags->convention, "Coefficients as stored for: raw, three, filament, unity, godot, babylon, ext-ibl")
      ->capture_default_str();
  sub->add_option("--rotate", flags->rotate, "Rotate the map first: yaw[,pitch[,roll]] in degrees (about +Y, +X, +Z)");
  sub->add_option("-o,--output", flags->output, "Write the results to this file instead of stdout");
  sub->add_option("--reconstruct", flags->reconstruct, "Write the reconstruction to this image; {} stands for the input's name");
  sub->add_option("--reconstruct-layout", flags->reconstructLayout, "Layout of the reconstruction (default: cube for .ktx2/.dds, else latlong)");
  sub->add_option("--reconstruct-size", flags->reconstructSize,
                  "Cube face edge, square map side, or lat-long height of the reconstruction (0 = 256, cube 128)")
      ->capture_default_str()
      ->check(ZeroOrBetween(2, 8192));
  sub->add_option("--from", flags->from, "Input layout when it cannot be recognised: mirrorball, angular, octahedral, ...");
  sub->add_option("--colorspace", flags->colorspace,
                  "Colour space of the input's texels, an OCIO name (default: sRGB for 8/16-bit files, linear for float)");
  sub->add_option("--nan", flags->nan, "NaN/Inf texels: zero (set to 0 with a warning) or fail")->capture_default_str();
  AddShardFlag(*sub, flags->shard, "the inputs (inputs K, K+N, ...)");
  AddCommonFlags(*sub, flags->common, true);
  sub->get_option("--json")->description("Print one JSON object per file, one per line");
  return {sub, [flags] { return RunSh(*flags); }};
}

}  // namespace probebake::cli
