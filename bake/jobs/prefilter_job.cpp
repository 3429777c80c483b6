#include "bake/jobs/prefilter_job.h"

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/gltf_ibl.h"
#include "probebake/formats/image_file.h"
#include "probebake/formats/texture_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/prefilter/dfg.h"
#include "probebake/resample/resample.h"

namespace probebake {
namespace {

std::string ConvolutionMethod(const PrefilterOptions& o, bool reference) {
  if (reference) return "exact over every texel";
  if (o.samples > 0) return std::to_string(o.samples) + " samples per texel" + (o.filteredImportance ? ", filtered importance sampling" : "");
  char tolerance[32];
  std::snprintf(tolerance, sizeof tolerance, "%g", o.tolerance);
  return std::string("over a texel hierarchy, tolerance ") + tolerance + " of the mean radiance per node";
}

std::map<std::string, std::string> ChainMetadata(const PrefilterOptions& o, int levels, bool reference) {
  return {{"probebake.layout", "cube"},
          {"probebake.model", LobeModelName(o.model)},
          {"probebake.roughness", "level k of " + std::to_string(levels) + ": perceptual roughness r = k/" + std::to_string(levels - 1) +
                                      ", GGX alpha = r^2" + (o.model == LobeModel::Ggx ? "" : ", exponent s = 2/alpha^2 - 2")},
          {"probebake.convolution", std::string(o.model == LobeModel::Ggx ? "split-sum GGX D(h)(n.l), n = v = r" : "normalised lobe") + ", " +
                                        ConvolutionMethod(o, reference)},
          {"probebake.units", "radiance in nits (cd/m^2)"},
          {"probebake.convention", "glTF frame, +Y up; faces +X -X +Y -Y +Z -Z (KTX2 rd)"}};
}

}  // namespace

std::vector<std::string> WriteChain(const std::string& path, std::vector<EnvMap> chain, const PrefilterOptions& options, bool reference,
                                    std::optional<PixelFormat> textureFormat, std::optional<ExrPixelType> exrPixelType,
                                    const std::map<std::string, std::string>& moreMetadata) {
  const auto format = ImageFormatFromPath(path);
  if (!format) throw UsageError("cannot write '" + path + "': unknown extension (known: " + KnownExtensions() + ")");
  auto metadata = ChainMetadata(options, int(chain.size()), reference);
  metadata.insert(moreMetadata.begin(), moreMetadata.end());
  std::vector<std::string> written;
  if (IsTextureFormat(*format)) {
    Texture tex;
    tex.format = textureFormat ? *textureFormat : PixelFormat::Rgba16f;
    tex.width = tex.height = chain[0].Width();
    tex.faceCount = 6;
    tex.metadata = metadata;
    const size_t levels = chain.size();
    for (EnvMap& level : chain) tex.levels.push_back(std::move(level.faces));
    WriteTextureFile(path, tex);
    written.push_back(path);
    if (*format == ImageFormat::Dds) {
      // DDS has no key/value data: a sidecar says what the levels are.
      const std::string sidecar = path + ".json";
      AtomicFile side(sidecar);
      nlohmann::json j(metadata);
      j["levels"] = levels;
      std::ofstream out(side.TempPath());
      out << j.dump(1) << "\n";
      out.close();
      if (!out) throw Error("cannot write '" + sidecar + "' (disk full?)");
      side.Commit();
      written.push_back(sidecar);
    }
    return written;
  }
  const std::filesystem::path p(path);
  EnvWriteOptions write;
  write.storage = EnvStorage::Faces;
  write.metadata = metadata;
  if (exrPixelType) write.exrPixelType = *exrPixelType;
  for (size_t k = 0; k < chain.size(); ++k) {
    const std::string name = (p.parent_path() / (p.stem().string() + "_L" + std::to_string(k) + p.extension().string())).string();
    for (const std::string& w : WriteEnvMap(name, std::move(chain[k]), write)) written.push_back(w);
  }
  return written;
}

Image DfgTable(int size, int samples) {
  Image lut(size, size);
  tbb::parallel_for(0, size, [&](int j) {
    for (int i = 0; i < size; ++i) {
      const Vec2 t = DfgTerms((i + 0.5) / size, (j + 0.5) / size, samples);
      float* p = lut.Texel(i, j);
      p[0] = float(t.x);
      p[1] = float(t.y);
      p[2] = 0.0f;
      p[3] = 1.0f;
    }
  });
  return lut;
}

namespace {

// Every check that needs no input, so that a bad spec or an output that cannot be written fails
// now, not after the work.
void CheckPrefilterSpec(const PrefilterSpec& spec) {
  const auto format = ImageFormatFromPath(spec.output);
  if (!format) throw UsageError("cannot write '" + spec.output + "': unknown extension (known: " + KnownExtensions() + ")");
  if (spec.textureFormat && !IsTextureFormat(*format))
    throw UsageError("--format " + std::string(Info(*spec.textureFormat).name) + " applies to .ktx2 and .dds outputs only");
  if (spec.exrPixelType && *format != ImageFormat::Exr) throw UsageError("--format half|float applies to .exr outputs only");
  if (!spec.autoSize && (spec.chain.size < 4 || spec.chain.size > 8192)) throw UsageError("--size must be between 4 and 8192");
  if ((spec.autoSize || spec.autoLevels) && !(spec.autoError > 0 && spec.autoError < 1)) throw UsageError("--error must be above 0 and below 1");
  if (spec.chain.samples < 0 || spec.chain.samples > (1 << 20)) throw UsageError("--samples must be between 1 and 1048576 (0: the convolution)");
  if (!spec.chain.filteredImportance && spec.chain.samples == 0) throw UsageError("--unfiltered applies to --samples N (the importance sampler)");
  if (!(spec.chain.tolerance >= 1e-6 && spec.chain.tolerance <= 1.0)) throw UsageError("--tolerance must be between 1e-6 and 1");
  if (!spec.autoSize && (spec.chain.levels < 0 || spec.chain.levels > 14 || (1 << std::max(0, spec.chain.levels - 1)) > spec.chain.size))
    throw UsageError("--levels " + std::to_string(spec.chain.levels) + " does not fit a " + std::to_string(spec.chain.size) + " face");
  ProtectInput(spec.input);    // no output may replace it (formats/atomic_file.h)
  CheckWritable(spec.output);  // a missing folder fails now, not after the work
  if (!spec.irradianceOutput.empty()) {
    if (!ImageFormatFromPath(spec.irradianceOutput))
      throw UsageError("cannot write '" + spec.irradianceOutput + "': unknown extension (known: " + KnownExtensions() + ")");
    CheckWritable(spec.irradianceOutput);
  }
  if (!spec.brdfLutOutput.empty()) {
    const auto f = ImageFormatFromPath(spec.brdfLutOutput);
    if (!f || (*f != ImageFormat::Exr && *f != ImageFormat::Ktx2))
      throw UsageError("cannot write '" + spec.brdfLutOutput + "': the DFG table is written as .exr or .ktx2");
    CheckWritable(spec.brdfLutOutput);
  }

  if (!spec.gltfOutput.empty()) {
    const std::string ext = std::filesystem::path(spec.gltfOutput).extension().string();
    if (ext != ".gltf" && ext != ".GLTF") throw UsageError("cannot write '" + spec.gltfOutput + "': --gltf writes a .gltf file");
    if (!spec.autoSize && (spec.chain.size & (spec.chain.size - 1)))
      throw UsageError("--gltf needs a power-of-two --size (EXT_lights_image_based images are powers of two), not " +
                       std::to_string(spec.chain.size));
    CheckWritable(spec.gltfOutput);
  }
}

// The map, its texels made finite (NaN and Inf to 0), and no output may replace its files.
LoadedEnvMap ReadPrefilterInput(const PrefilterSpec& spec, PrefilterReport& report) {
  LoadedEnvMap in = ReadEnvMap(spec.input, spec.read);
  for (const std::string& f : in.files) ProtectInput(f);
  report.warnings = in.warnings;
  SanitizeTexels(in.map.faces, in.files.size() == 1 ? in.files[0] : spec.input, NanPolicy::Zero, report.warnings);
  return in;
}

// The chain's options with --size auto and --levels auto chosen from the map, and the metadata
// that records the choices.
struct ChainShape {
  PrefilterOptions options;
  std::map<std::string, std::string> autoMetadata;
};

ChainShape ChooseChainShape(const PrefilterSpec& spec, const EnvMap& map, PrefilterReport& report) {
  PrefilterOptions options = spec.chain;
  std::map<std::string, std::string> autoMetadata;
  char text[256];
  if (spec.autoSize) {
    report.sizeChoice = AutoChainSize(map, spec.autoError);
    options.size = report.sizeChoice->size;
    std::snprintf(text, sizeof text, "%d: level 0 upsampled to the map's own %d differs by %.4g (relative RMS; at half the size %.4g), target %g",
                  options.size, report.sizeChoice->resolution, report.sizeChoice->error, report.sizeChoice->coarserError, spec.autoError);
    autoMetadata["probebake.auto_size"] = text;
    if (options.levels > 14 || (1 << std::max(0, options.levels - 1)) > options.size)
      throw UsageError("--levels " + std::to_string(options.levels) + " does not fit the " + std::to_string(options.size) +
                       " face --size auto chose for '" + spec.input + "'");
  }
  if (spec.autoLevels) {
    report.levelsChoice = AutoChainLevels(map, options, spec.autoError);
    options.levels = report.levelsChoice->levels;
    std::snprintf(text, sizeof text,
                  "%d: blending adjacent levels reproduces the %d-level chain within %.4g (relative RMS; one level fewer: %.4g or more), target %g",
                  options.levels, DefaultLevelCount(options.size), report.levelsChoice->error, report.levelsChoice->fewerError, spec.autoError);
    autoMetadata["probebake.auto_levels"] = text;
  }
  return {options, autoMetadata};
}

std::vector<EnvMap> BuildChain(const EnvMap& map, const PrefilterOptions& options, bool reference) {
  if (!reference) return PrefilterChain(map, options);
  PrefilterOptions base = options;
  base.levels = 1;                              // level 0 only: the reference convolves it
  base.tolerance = kDefaultPrefilterTolerance;  // and it is exact (a coarse tolerance would make it the fast conversion)
  return PrefilterChainReference(PrefilterChain(map, base)[0], options);
}

// --irradiance: a cube texture for .ktx2 / .dds, six face images otherwise.
std::vector<std::string> WriteIrradiance(const PrefilterSpec& spec, EnvMap irradiance) {
  const auto f = ImageFormatFromPath(spec.irradianceOutput);
  EnvWriteOptions write;
  write.storage = IsTextureFormat(*f) ? EnvStorage::Cube : EnvStorage::Faces;
  write.metadata = {
      {"probebake.irradiance", "E(n)/pi: the radiance of a white Lambertian surface, " +
                                   std::string(spec.irradianceMethod == IrradianceMethod::Sh9 ? "through 9 SH coefficients" : "by brute force")}};
  return WriteEnvMap(spec.irradianceOutput, std::move(irradiance), write);
}

// --brdf-lut: the DFG table, RG16F (RG32F when --format asks for 32-bit floats) as KTX2, or
// 32-bit float EXR.
void WriteDfgTable(const PrefilterSpec& spec) {
  const Image lut = DfgTable(spec.brdfLutSize, 1024);
  Texture t = SingleImageTexture(
      lut, {{"probebake.dfg", "x = n.v, y = roughness (row 0 = 0); R = A, G = B: specular = F0 A + B; height-correlated Smith GGX"}});
  t.format = spec.textureFormat && (*spec.textureFormat == PixelFormat::Rgba32f || *spec.textureFormat == PixelFormat::Rg32f) ? PixelFormat::Rg32f
                                                                                                                              : PixelFormat::Rg16f;
  ImageWriteOptions exr;
  exr.exrPixelType = ExrPixelType::Float;
  WriteTextureFile(spec.brdfLutOutput, t, exr);
}

}  // namespace

PrefilterReport RunPrefilter(const PrefilterSpec& spec) {
  CheckPrefilterSpec(spec);
  PrefilterReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const LoadedEnvMap in = ReadPrefilterInput(spec, report);
  // The automatic choices, from the map, before the chain is made with them.
  const ChainShape shape = ChooseChainShape(spec, in.map, report);
  report.size = shape.options.size;
  std::vector<EnvMap> chain = BuildChain(in.map, shape.options, spec.reference);
  report.levels = int(chain.size());

  // What needs the chain first, so that writing it can take it apart.
  EnvMap irradiance;
  if (!spec.irradianceOutput.empty())
    irradiance = IrradianceCube(spec.irradianceMethod == IrradianceMethod::Sh9 ? chain[0] : Resample(chain[0], Layout::Cube, 64, 64),
                                spec.irradianceSize, spec.irradianceMethod);
  OutputBatch outputs;  // every file of the run renamed into place together, at the end
  std::vector<std::string> gltfWritten;
  if (!spec.gltfOutput.empty()) {
    const GltfIblReport gltf = WriteGltfIbl(spec.gltfOutput, chain);
    gltfWritten = gltf.written;
    report.gltfIntensity = gltf.intensity;
  }
  report.written =
      WriteChain(spec.output, std::move(chain), shape.options, spec.reference, spec.textureFormat, spec.exrPixelType, shape.autoMetadata);
  report.written.insert(report.written.end(), gltfWritten.begin(), gltfWritten.end());
  if (!spec.irradianceOutput.empty())
    for (const std::string& w : WriteIrradiance(spec, std::move(irradiance))) report.written.push_back(w);
  if (!spec.brdfLutOutput.empty()) {
    WriteDfgTable(spec);
    report.written.push_back(spec.brdfLutOutput);
  }
  outputs.Commit();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace probebake
