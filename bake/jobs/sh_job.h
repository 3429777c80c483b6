#pragma once
// `probebake sh`, one file: read a map, project it to SH, rotate, window, convert to a preset,
// and optionally write its reconstruction. The batch command calls this once per file.
#include <optional>
#include <string>
#include <vector>

#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/sh/convention.h"
#include "probebake/sh/rotation.h"
#include "probebake/sh/window.h"

namespace probebake {

struct ShSpec {
  EnvReadOptions read;
  int coeffs = 9;
  ShWindow window = ShWindow::None;
  // The window keeps irradiance (not radiance) non-negative, `raw` output holds irradiance
  // coefficients Â_l L_i, and the reconstruction is irradiance.
  bool irradiance = false;
  ShConvention convention = ShConvention::Raw;
  std::optional<Mat3> rotation;
  NanPolicy nan = NanPolicy::Zero;
  // The reconstruction image, empty for none; its layout follows the extension unless given.
  std::string reconstructPath;
  std::optional<EnvStorage> reconstructStorage;
  int reconstructSize = 0;  // 0: 256-high lat-long, 128² cube faces, 256² square maps
};

struct ShFileResult {
  std::string file;
  ShCoeffs radiance;  // raw, rotated, windowed
  ShCoeffs stored;    // what the convention stores (irradiance coefficients for raw + --irradiance)
  WindowedSh window;  // the window's factors and what it cost
  NonFiniteCounts bad;
  std::vector<std::string> warnings, written;
};

ShFileResult ProjectShFile(const std::string& path, const ShSpec& spec);

}  // namespace probebake
