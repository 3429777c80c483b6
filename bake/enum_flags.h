#pragma once
// Every flag whose value names one of a set (a layout, a policy, a pixel format, a lobe, an SH
// window or convention), parsed in one place for every command. Each returns the value or throws
// a UsageError (exit 2) that names the flag, the bad value and the valid ones.
#include <optional>
#include <string>

#include "probebake/formats/env_map_file.h"
#include "probebake/formats/image_file.h"
#include "probebake/formats/texture.h"
#include "probebake/image/sanitize.h"
#include "probebake/prefilter/lobes.h"
#include "probebake/sh/convention.h"
#include "probebake/sh/window.h"

namespace probebake::cli {

// --from, --to, --reconstruct-layout: any storage `convert` knows ("unknown layout (known: ...)").
EnvStorage LayoutFlag(const std::string& flag, const std::string& value);
// The same when given, nothing when `value` is empty (the flag was not given).
std::optional<EnvStorage> OptionalLayoutFlag(const std::string& flag, const std::string& value);

NanPolicy NanFlag(const std::string& value);            // --nan zero|fail
NegativePolicy NegativeFlag(const std::string& value);  // --negative keep|zero|fail

// --format: half|float for EXR outputs, a texture pixel format for KTX2 / DDS; neither when empty.
struct FormatChoice {
  std::optional<ExrPixelType> exr;
  std::optional<PixelFormat> texture;
};
FormatChoice FormatFlag(const std::string& value);

LobeModel ModelFlag(const std::string& value);          // --model ggx|phong|blinn
ShWindow WindowFlag(const std::string& value);          // --window none|hann|lanczos|auto
ShConvention ConventionFlag(const std::string& value);  // --convention raw|three|...
// --coeffs: one of the counts `allowed` lists ("must be 4, 9 or 16").
int CoeffsFlag(int value, std::initializer_list<int> allowed);

}  // namespace probebake::cli
