#include "bake/jobs/capture_job.h"

#include <chrono>
#include <cmath>

#include "probebake/transport/capture.h"
#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/bake_limits.h"
#include "bake/jobs/bake_world.h"
#include "bake/jobs/convert_job.h"
#include "probebake/formats/image_file.h"
#include "probebake/resample/resample.h"

namespace probebake {

CaptureReport RunCapture(const CaptureSpec& spec) {
  const auto format = ImageFormatFromPath(spec.output);
  if (!format) throw UsageError("cannot write '" + spec.output + "': unknown extension (known: " + KnownExtensions() + ")");
  if (!WithinLimit(spec.size, limits::kCaptureSize)) throw UsageError("--size " + LimitText(limits::kCaptureSize));
  if (!WithinLimit(spec.samples, limits::kCaptureSamples)) throw UsageError("--samples " + LimitText(limits::kCaptureSamples));
  ProtectBakeInputs(spec.scenePath, spec.bake);
  CheckWritable(spec.output);
  if (!spec.prefilterOutput.empty()) {
    if (!ImageFormatFromPath(spec.prefilterOutput))
      throw UsageError("cannot write '" + spec.prefilterOutput + "': unknown extension (known: " + KnownExtensions() + ")");
    CheckWritable(spec.prefilterOutput);
  }
  CaptureReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const LoadedBakeWorld loaded(spec.scenePath, spec.bake);
  report.warnings = loaded.Warnings();
  const EnvMap cube = CaptureCube(loaded.World(), spec.at, spec.size, spec.samples, spec.bake.probe.seed);
  for (const Image& face : cube.faces)  // checked before anything is written
    for (size_t k = 0; k < face.TexelCount() * 4; ++k)
      if (!std::isfinite(face.Data()[k]))
        throw Error("cannot capture '" + spec.scenePath +
                    "': the radiance is not a finite 32-bit float; the environment, the ambient or a light is too bright");

  EnvWriteOptions write;
  write.storage = OutputStorage(*format, spec.to);
  write.metadata = {{"probebake.capture", "radiance at (" + std::to_string(spec.at.x) + ", " + std::to_string(spec.at.y) + ", " +
                                              std::to_string(spec.at.z) + "), nits; " + std::to_string(spec.samples) + " rays per texel"}};
  const Layout layout = StorageLayout(write.storage);
  EnvMap out = cube;
  if (layout != Layout::Cube) {
    int w, h;
    LayoutDimensions(layout, layout == Layout::LatLong ? spec.size * 2 : spec.size * 4, w, h);
    out = Resample(cube, layout, w, h);
  }
  OutputBatch outputs;  // the capture and its chain renamed into place together
  report.written = WriteEnvMap(spec.output, out, write);
  if (!spec.prefilterOutput.empty()) {
    PrefilterOptions o = spec.prefilter;
    o.size = spec.size;
    for (const std::string& w : WriteChain(spec.prefilterOutput, PrefilterChain(cube, o), o, false)) report.written.push_back(w);
  }
  outputs.Commit();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace probebake
