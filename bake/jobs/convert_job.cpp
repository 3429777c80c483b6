#include "bake/jobs/convert_job.h"

#include <chrono>
#include <cmath>

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/image_file.h"

namespace probebake {

int DefaultOutputSize(const EnvMap& input, Layout output) {
  const double texels = double(input.Width()) * input.Height() * input.FaceCount();
  const double perUnit = double(Traits(output).faces * Traits(output).aspect);  // texels per size²
  const double size = std::sqrt(texels / perUnit);
  return std::max(2, int(std::exp2(std::round(std::log2(size)))));
}

ConvertReport ConvertFile(const ConvertSpec& spec) {
  ConvertReport report;
  const auto outFormat = ImageFormatFromPath(spec.output);
  if (!outFormat) throw UsageError("cannot write '" + spec.output + "': unknown extension (known: " + KnownExtensions() + ")");
  if (*outFormat == ImageFormat::Jpeg || *outFormat == ImageFormat::Tiff) {
    // Readable inputs, but not outputs anyone bakes to: say so rather than guess.
    throw UsageError("cannot write '" + spec.output + "': outputs are .exr, .hdr, .png, .ktx2 or .dds");
  }
  report.outputStorage = OutputStorage(*outFormat, spec.to);
  if (IsTextureFormat(*outFormat) && IsAtlas(report.outputStorage))
    throw UsageError("cannot write '" + spec.output + "': a KTX2 / DDS file holds a cube or one 2-D map, not an atlas");
  if (!IsTextureFormat(*outFormat) && report.outputStorage == EnvStorage::Cube)
    throw UsageError("cannot write '" + spec.output + "': --to cube needs .ktx2 or .dds (or use --to faces, hcross, vcross, hstrip, vstrip)");
  if (spec.textureFormat && (*spec.textureFormat == PixelFormat::Rg16f || *spec.textureFormat == PixelFormat::Rg32f))
    throw UsageError("--format " + std::string(Info(*spec.textureFormat).name) +
                     ": two channels cannot hold an environment map (they are for the DFG table)");
  if (spec.textureFormat && !IsTextureFormat(*outFormat))
    throw UsageError("--format " + std::string(Info(*spec.textureFormat).name) + " applies to .ktx2 and .dds outputs only");
  if (spec.exrPixelType && *outFormat != ImageFormat::Exr) throw UsageError("--format half|float applies to .exr outputs only");

  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  const auto t0 = Clock::now();
  report.input = ReadEnvMap(spec.input, spec.read);
  for (const std::string& f : report.input.files) ProtectInput(f);  // the output must not replace it
  const auto t1 = Clock::now();
  report.readSeconds = seconds(t0, t1);
  report.warnings = report.input.warnings;
  EnvMap& map = report.input.map;
  const std::string& inName = report.input.files.size() == 1 ? report.input.files[0] : spec.input;
  report.bad = SanitizeTexels(map.faces, inName, spec.nan, report.warnings, spec.negative);
  if (spec.measureEnergy) report.inputIntegral = IntegrateSphere(map);

  const Layout outLayout = StorageLayout(report.outputStorage);
  if (spec.size < 0) throw UsageError("--size must be positive");
  const int size = spec.size > 0 ? spec.size : DefaultOutputSize(map, outLayout);
  if (size < 2) throw UsageError("--size must be at least 2");
  if (size > 32768) throw UsageError("--size " + std::to_string(size) + " is larger than 32768");
  LayoutDimensions(outLayout, size, report.outputWidth, report.outputHeight);
  const auto t2 = Clock::now();
  EnvMap out = Resample(map, outLayout, report.outputWidth, report.outputHeight, spec.resample);
  const auto t3 = Clock::now();
  report.resampleSeconds = seconds(t2, t3);
  if (spec.measureEnergy) report.outputIntegral = IntegrateSphere(out);

  EnvWriteOptions write;
  write.storage = report.outputStorage;
  if (spec.textureFormat) write.textureFormat = *spec.textureFormat;
  if (spec.exrPixelType) write.exrPixelType = *spec.exrPixelType;
  write.colorspace = spec.outputColorspace;
  write.mipLevels = spec.mipLevels;
  const std::string prefix = *outFormat == ImageFormat::Exr ? "probebake:" : "probebake.";
  write.metadata[prefix + "layout"] = EnvStorageName(report.outputStorage);
  write.metadata[prefix + "units"] = "radiance (nits)";
  const auto t4 = Clock::now();
  report.written = WriteEnvMap(spec.output, std::move(out), write);
  report.writeSeconds = seconds(t4, Clock::now());
  return report;
}

}  // namespace probebake
