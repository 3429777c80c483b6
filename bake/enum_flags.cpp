#include "bake/enum_flags.h"

#include "probebake/core/error.h"

namespace probebake::cli {

EnvStorage LayoutFlag(const std::string& flag, const std::string& value) {
  const auto storage = ParseEnvStorage(value);
  if (!storage) throw UsageError(flag + " " + value + ": unknown layout (known: " + EnvStorageNames() + ")");
  return *storage;
}

std::optional<EnvStorage> OptionalLayoutFlag(const std::string& flag, const std::string& value) {
  if (value.empty()) return std::nullopt;
  return LayoutFlag(flag, value);
}

NanPolicy NanFlag(const std::string& value) {
  if (value == "zero") return NanPolicy::Zero;
  if (value == "fail") return NanPolicy::Fail;
  throw UsageError("--nan " + value + ": must be zero or fail");
}

ResampleQuality QualityFlag(const std::string& value) {
  if (value == "exact") return ResampleQuality::Exact;
  if (value == "fast") return ResampleQuality::Fast;
  throw UsageError("--quality " + value + ": must be exact or fast");
}

NegativePolicy NegativeFlag(const std::string& value) {
  if (value == "keep") return NegativePolicy::Keep;
  if (value == "zero") return NegativePolicy::Zero;
  if (value == "fail") return NegativePolicy::Fail;
  throw UsageError("--negative " + value + ": must be keep, zero or fail");
}

FormatChoice FormatFlag(const std::string& value) {
  FormatChoice choice;
  if (value.empty()) return choice;
  if (value == "half") choice.exr = ExrPixelType::Half;
  else if (value == "float") choice.exr = ExrPixelType::Float;
  else if (auto pf = ParsePixelFormat(value)) choice.texture = *pf;
  else throw UsageError("--format " + value + ": unknown (EXR: half, float; KTX2/DDS: " + PixelFormatNames() + ")");
  return choice;
}

LobeModel ModelFlag(const std::string& value) {
  const auto model = ParseLobeModel(value);
  if (!model) throw UsageError("--model " + value + ": unknown (known: ggx, phong, blinn)");
  return *model;
}

ShWindow WindowFlag(const std::string& value) {
  const auto window = ParseShWindow(value);
  if (!window) throw UsageError("--window " + value + ": unknown (known: none, hann, lanczos, auto)");
  return *window;
}

ShConvention ConventionFlag(const std::string& value) {
  const auto convention = ParseShConvention(value);
  if (!convention) throw UsageError("--convention " + value + ": unknown (known: " + ShConventionNames() + ")");
  return *convention;
}

int CoeffsFlag(int value, std::initializer_list<int> allowed) {
  std::string names;
  size_t k = 0;
  for (int n : allowed) {
    if (n == value) return value;
    names += (k == 0 ? "" : k + 1 == allowed.size() ? " or " : ", ") + std::to_string(n);
    ++k;
  }
  throw UsageError("--coeffs " + std::to_string(value) + ": must be " + names);
}

}  // namespace probebake::cli
