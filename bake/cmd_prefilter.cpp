// probebake prefilter IN -o OUT: roughness mip chains, irradiance maps and the DFG table.
#include <nlohmann/json.hpp>

#include <iostream>

#include "bake/command.h"
#include "bake/enum_flags.h"
#include "core/error.h"
#include "formats/prefilter_job.h"

namespace probebake::cli {
namespace {

struct PrefilterFlags {
  std::string input, output, model = "ggx", format, from, colorspace, irradiance, irradianceMethod = "sh", brdfLut, gltf;
  int size = 256, levels = 0, samples = 0, irradianceSize = 32, brdfLutSize = 128;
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
  spec.chain.size = f.size;
  spec.chain.levels = f.levels;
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
  if (f.common.json) {
    nlohmann::json j;
    j["written"] = r.written;
    j["levels"] = r.levels;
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
  sub->add_option("--size", f->size, "Face edge of level 0")->capture_default_str();
  sub->add_option("--levels", f->levels, "Levels (0: down to 4x4 faces)")->capture_default_str();
  sub->add_option("--samples", f->samples, "Sum N filtered importance samples per texel instead of the convolution (0: the convolution)")->capture_default_str();
  sub->add_option("--tolerance", f->tolerance, "Error per texel-group of the convolution, as a fraction of the map's mean radiance (larger: faster)")->capture_default_str();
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
