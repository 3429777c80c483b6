// probebake prefilter IN -o OUT: roughness mip chains, irradiance maps and the DFG table.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "bake/command.h"
#include "bake/enum_flags.h"
#include "probebake/core/error.h"
#include "bake/jobs/prefilter_job.h"

namespace probebake::cli {
namespace {

struct PrefilterFlags {
  std::string input, output, model = "ggx", format, from, colorspace, irradiance, irradianceMethod = "sh", brdfLut, gltf;
  std::string size = "256", levels = "0";  // or auto
  int samples = 0, irradianceSize = 32, brdfLutSize = 128;
  double error = 0;  // 0: not given
  double tolerance = kDefaultPrefilterTolerance;
  bool reference = false, unfiltered = false;
  CommonFlags common;
};

int RunPrefilterCommand(const PrefilterFlags& f) {
  const auto threadLimit = LimitThreads(f.common.threads);
  PrefilterSpec spec;
  spec.input = f.input;
  spec.output = f.output;
  spec.chain.model = ModelFlag(f.model);
  // A whole number, or auto (chosen from the map for --error, prefilter/chain_auto.h).
  auto number = [](const std::string& text, const char* flag) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || v < 0 || v > 1 << 20) throw UsageError(std::string(flag) + " " + text + ": a whole number or auto");
    return int(v);
  };
  spec.autoSize = f.size == "auto";
  spec.autoLevels = f.levels == "auto";
  if (!spec.autoSize) spec.chain.size = number(f.size, "--size");
  if (!spec.autoLevels) spec.chain.levels = number(f.levels, "--levels");
  if (f.error > 0 && !spec.autoSize && !spec.autoLevels) throw UsageError("--error is the target of --size auto and --levels auto: give one of them");
  if (f.error > 0) spec.autoError = f.error;
  spec.chain.samples = f.samples;
  spec.chain.tolerance = f.tolerance;
  spec.chain.filteredImportance = !f.unfiltered;
  spec.reference = f.reference;
  const FormatChoice format = FormatFlag(f.format);
  spec.exrPixelType = format.exr;
  spec.textureFormat = format.texture;
  spec.read.from = OptionalLayoutFlag("--from", f.from);
  spec.read.colorspace = f.colorspace;
  spec.irradianceOutput = f.irradiance;
  if (f.irradianceMethod == "sh") spec.irradianceMethod = IrradianceMethod::Sh9;
  else if (f.irradianceMethod == "brute") spec.irradianceMethod = IrradianceMethod::BruteForce;
  else throw UsageError("--irradiance-method " + f.irradianceMethod + ": must be sh or brute");
  if (f.irradianceSize < 1 || f.irradianceSize > 1024) throw UsageError("--irradiance-size must be between 1 and 1024");
  spec.irradianceSize = f.irradianceSize;
  spec.brdfLutOutput = f.brdfLut;
  if (f.brdfLutSize < 2 || f.brdfLutSize > 4096) throw UsageError("--brdf-lut-size must be between 2 and 4096");
  spec.brdfLutSize = f.brdfLutSize;
  spec.gltfOutput = f.gltf;

  const PrefilterReport r = RunPrefilter(spec);
  for (const std::string& w : r.warnings) Warn("prefilter", w, f.common);
  WarnHalfClamps("prefilter", f.common);
  if (r.sizeChoice && !f.common.quiet)
    std::fprintf(stderr,
                 "probebake prefilter: --size auto: %d (level 0 upsampled to the map's own %d differs by %.4g, at half the size %.4g; target %g)\n",
                 r.size, r.sizeChoice->resolution, r.sizeChoice->error, r.sizeChoice->coarserError, spec.autoError);
  if (r.levelsChoice && !f.common.quiet)
    std::fprintf(stderr,
                 "probebake prefilter: --levels auto: %d (blending adjacent levels reproduces the full chain within %.4g, one level fewer %.4g or "
                 "more; target %g)\n",
                 r.levels, r.levelsChoice->error, r.levelsChoice->fewerError, spec.autoError);
  if (f.common.json) {
    nlohmann::json j;
    j["written"] = r.written;
    j["levels"] = r.levels;
    j["size"] = r.size;
    if (r.sizeChoice)
      j["auto_size"] = {{"size", r.size},
                        {"error", r.sizeChoice->error},
                        {"resolution", r.sizeChoice->resolution},
                        {"coarser_error", r.sizeChoice->coarserError},
                        {"target", spec.autoError}};
    if (r.levelsChoice)
      j["auto_levels"] = {
          {"levels", r.levels}, {"error", r.levelsChoice->error}, {"fewer_error", r.levelsChoice->fewerError}, {"target", spec.autoError}};
    j["model"] = f.model;
    j["seconds"] = r.seconds;
    if (!f.gltf.empty()) j["gltf_intensity"] = r.gltfIntensity;
    std::cout << j.dump() << "\n";
  } else if (!f.common.quiet) {
    for (const std::string& file : r.written) std::cout << file << "\n";
    if (f.common.verbose) std::cerr << "probebake prefilter: " << r.levels << " levels in " << r.seconds << " s\n";
  }
  return 0;
}

}  // namespace

Command RegisterPrefilter(CLI::App& app) {
  auto f = std::make_shared<PrefilterFlags>();
  CLI::App* sub = app.add_subcommand("prefilter", "Roughness mip chains, irradiance maps and the split-sum DFG table");
  sub->add_option("input", f->input, "Environment map (any layout convert reads)")->required();
  sub->add_option("-o,--output", f->output, "The chain: .ktx2/.dds cube with every level, or .exr/.hdr/.png per level and face")->required();
  sub->add_option("--model", f->model, "Lobe: ggx, phong, blinn")->capture_default_str();
  sub->add_option("--size", f->size, "Face edge of level 0, or auto (from the map's content for --error)")->capture_default_str();
  sub->add_option("--levels", f->levels, "Levels (0: down to 4x4 faces), or auto (from the map's content for --error)")->capture_default_str();
  sub->add_option("--error", f->error, "The target of --size auto and --levels auto, relative RMS (default 0.01)")->check(Between(1e-6, 0.999));
  sub->add_option("--samples", f->samples, "Sum N filtered importance samples per texel instead of the convolution (0: the convolution)")
      ->capture_default_str();
  sub->add_option("--tolerance", f->tolerance,
                  "Error per texel-group of the convolution, as a fraction of the map's mean radiance (larger: faster; from 0.1 up level 0 is the "
                  "fast conversion)")
      ->capture_default_str();
  sub->add_flag("--reference", f->reference, "Exact convolution over every texel (slow: small sizes, tests)");
  sub->add_flag("--unfiltered", f->unfiltered, "With --samples: plain importance sampling, without filtered importance sampling (shows fireflies)");
  sub->add_option("--format", f->format, "Pixel format: EXR half|float; KTX2/DDS rgba16f, rgba32f, b10g11r11, e5b9g9r9, rgba8srgb");
  sub->add_option("--irradiance", f->irradiance, "Also write the irradiance map (E/pi) to this file");
  sub->add_option("--irradiance-method", f->irradianceMethod, "Irradiance through sh (9 coefficients) or brute (every texel)")->capture_default_str();
  sub->add_option("--irradiance-size", f->irradianceSize, "Face edge of the irradiance map")->capture_default_str()->check(Between(1, 1024));
  sub->add_option("--brdf-lut", f->brdfLut, "Also write the split-sum DFG table (.exr or .ktx2)");
  sub->add_option("--brdf-lut-size", f->brdfLutSize, "Edge of the DFG table")->capture_default_str()->check(Between(2, 4096));
  sub->add_option("--gltf", f->gltf, "Also write the chain as a glTF EXT_lights_image_based light (.gltf and RGBD PNGs beside it)");
  sub->add_option("--from", f->from, "Input layout when it cannot be recognised");
  sub->add_option("--colorspace", f->colorspace, "Colour space of the input's texels, an OCIO name");
  AddCommonFlags(*sub, f->common, true);
  return {sub, [f] { return RunPrefilterCommand(*f); }};
}

}  // namespace probebake::cli
