// probebake convert IN -o OUT: environment maps between layouts and formats.
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

#include "bake/command.h"
#include "bake/enum_flags.h"
#include "probebake/core/error.h"
#include "bake/jobs/convert_job.h"

namespace probebake::cli {
namespace {

struct ConvertFlags {
  std::string input, output, from, to, format, colorspace, inputColorspace, nan = "zero", negative = "keep", quality = "exact";
  int size = 0, mips = 1;
  CommonFlags common;
};

double RelativeDrift(double before, double after) { return before != 0.0 ? (after - before) / std::abs(before) : (after == 0.0 ? 0.0 : INFINITY); }

int RunConvert(const ConvertFlags& f) {
  const auto threadLimit = LimitThreads(f.common.threads);
  ConvertSpec spec;
  spec.input = f.input;
  spec.output = f.output;
  spec.read.from = OptionalLayoutFlag("--from", f.from);
  spec.to = OptionalLayoutFlag("--to", f.to);
  const FormatChoice format = FormatFlag(f.format);
  spec.exrPixelType = format.exr;
  spec.textureFormat = format.texture;
  spec.read.colorspace = f.inputColorspace;
  spec.outputColorspace = f.colorspace;
  spec.size = f.size;
  spec.mipLevels = f.mips;
  spec.nan = NanFlag(f.nan);
  spec.negative = NegativeFlag(f.negative);
  spec.resample.quality = QualityFlag(f.quality);
  spec.measureEnergy = f.common.json || f.common.verbose;  // the drift only they print

  const ConvertReport r = ConvertFile(spec);
  for (const std::string& w : r.warnings) Warn("convert", w, f.common);
  WarnHalfClamps("convert", f.common);

  double drift[3];
  for (int c = 0; c < 3; ++c) drift[c] = RelativeDrift(r.inputIntegral.rgb[c], r.outputIntegral.rgb[c]);
  if (f.common.json) {
    nlohmann::json j;
    j["input"] = r.input.files;
    j["input_layout"] = EnvStorageName(r.input.storage);
    j["input_size"] = {r.input.map.Width(), r.input.map.Height()};
    j["output"] = r.written;
    j["output_layout"] = EnvStorageName(r.outputStorage);
    j["output_size"] = {r.outputWidth, r.outputHeight};
    j["nan"] = r.bad.nan;
    j["inf"] = r.bad.inf;
    j["negative"] = r.bad.negative;
    j["energy_drift"] = {drift[0], drift[1], drift[2]};
    std::cout << j.dump() << "\n";
  } else if (!f.common.quiet) {
    for (const std::string& file : r.written) std::cout << file << "\n";
    if (f.common.verbose) {
      std::cerr << "probebake convert: " << EnvStorageName(r.input.storage) << " " << r.input.map.Width() << "x" << r.input.map.Height() << " -> "
                << EnvStorageName(r.outputStorage) << " " << r.outputWidth << "x" << r.outputHeight << "; solid-angle integral drift R " << drift[0]
                << " G " << drift[1] << " B " << drift[2] << "\n"
                << "probebake convert: read " << r.readSeconds << " s, resample " << r.resampleSeconds << " s, write " << r.writeSeconds << " s\n";
    }
  }
  return 0;
}

}  // namespace

Command RegisterConvert(CLI::App& app) {
  auto flags = std::make_shared<ConvertFlags>();
  CLI::App* sub = app.add_subcommand("convert", "Convert an environment map between layouts and formats");
  sub->add_option("input", flags->input, "Input map (.exr .hdr .png .jpg .tif .ktx2 .dds, or NAME_px.EXT of six faces)")->required();
  sub->add_option("-o,--output", flags->output, "Output file; the format follows the extension (.exr .hdr .png .ktx2 .dds)")->required();
  sub->add_option("--from", flags->from, "Input layout when it cannot be recognised: " + EnvStorageNames());
  sub->add_option("--to", flags->to, "Output layout (default: cube for .ktx2/.dds, else latlong): " + EnvStorageNames());
  sub->add_option("--size", flags->size, "Cube face edge, square map side, or lat-long height (0 = keep the input's texel count)")
      ->capture_default_str()
      ->check(ZeroOrBetween(2, 32768));
  sub->add_option("--format", flags->format, "Pixel format: EXR half|float (default half); KTX2/DDS " + PixelFormatNames() + " (default rgba16f)");
  sub->add_option("--colorspace", flags->inputColorspace,
                  "Colour space of the input's texels, an OCIO name (default: sRGB for 8/16-bit files, linear for float)");
  sub->add_option("--output-colorspace", flags->colorspace, "Colour space 8-bit outputs are encoded to (default sRGB)");
  sub->add_option("--mips", flags->mips, "KTX2/DDS mip levels (1 = none, 0 = full chain)")->capture_default_str()->check(Between(0, 16));
  sub->add_option("--quality", flags->quality, "exact (each texel the exact mean over its footprint) or fast (bilinear taps; not energy exact)")
      ->capture_default_str();
  sub->add_option("--nan", flags->nan, "NaN/Inf texels: zero (set to 0 with a warning) or fail")->capture_default_str();
  sub->add_option("--negative", flags->negative, "Texels with a negative channel: keep (with a warning), zero (clamp to 0) or fail")
      ->capture_default_str();
  AddCommonFlags(*sub, flags->common, true);
  return {sub, [flags] { return RunConvert(*flags); }};
}

}  // namespace probebake::cli
