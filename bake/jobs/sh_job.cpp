#include "bake/jobs/sh_job.h"

#include <tbb/parallel_for.h>

#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "bake/jobs/convert_job.h"
#include "probebake/formats/image_file.h"
#include "probebake/sh/projection.h"

namespace probebake {
namespace {

EnvMap Reconstruct(const ShCoeffs& sh, Layout layout, int width, int height) {
  EnvMap map = MakeEnvMap(layout, width, height);
  for (int face = 0; face < map.FaceCount(); ++face)
    tbb::parallel_for(0, height, [&](int j) {
      for (int i = 0; i < width; ++i) {
        const Vec3 d = TexelPointToDirection(layout, width, height, {face, i + 0.5, j + 0.5});
        const ShRgb v = EvaluateSh(sh, d);
        float* t = map.faces[face].Texel(i, j);
        // A reconstruction can ring below zero (that is what --window is for); the image shows
        // the clamped radiance, as a renderer would.
        for (int c = 0; c < 3; ++c) t[c] = float(std::max(0.0, v[c]));
        t[3] = TexelInDomain(layout, width, height, i, j) ? 1.0f : 0.0f;
      }
    });
  return map;
}

}  // namespace

ShFileResult ProjectShFile(const std::string& path, const ShSpec& spec) {
  ShFileResult r;
  r.file = path;
  LoadedEnvMap loaded = ReadEnvMap(path, spec.read);
  for (const std::string& f : loaded.files) ProtectInput(f);  // --reconstruct must not replace it
  r.warnings = loaded.warnings;
  const std::string& name = loaded.files.size() == 1 ? loaded.files[0] : path;
  r.bad = SanitizeTexels(loaded.map.faces, name, spec.nan, r.warnings);

  ShCoeffs radiance = ProjectEnvMap(loaded.map, spec.coeffs);
  if (spec.rotation) radiance = RotateSh(radiance, *spec.rotation);
  // The window is chosen on what must stay non-negative, and applied to the radiance: windowing
  // radiance by w_l windows irradiance by the same w_l.
  r.window = ApplyShWindow(spec.irradiance ? RadianceToIrradiance(radiance) : radiance, spec.window);
  r.radiance = ScaleBands(radiance, r.window.bandFactor.data());
  r.stored = spec.irradiance && spec.convention == ShConvention::Raw ? RadianceToIrradiance(r.radiance) : ToConvention(r.radiance, spec.convention);

  if (!spec.reconstructPath.empty()) {
    const auto format = ImageFormatFromPath(spec.reconstructPath);
    if (!format) throw UsageError("cannot write '" + spec.reconstructPath + "': unknown extension");
    const EnvStorage storage = OutputStorage(*format, spec.reconstructStorage);
    const Layout layout = StorageLayout(storage);
    const int size = spec.reconstructSize > 0 ? spec.reconstructSize : (layout == Layout::Cube ? 128 : 256);
    int w, h;
    LayoutDimensions(layout, size, w, h);
    EnvMap image = Reconstruct(spec.irradiance ? RadianceToIrradiance(r.radiance) : r.radiance, layout, w, h);
    EnvWriteOptions write;
    write.storage = storage;
    r.written = WriteEnvMap(spec.reconstructPath, std::move(image), write);
  }
  return r;
}

}  // namespace probebake
