#include "bake/command.h"

#include <tbb/global_control.h>

#include <cmath>

#include "probebake/formats/half_float.h"
#include <iostream>
#include <stdexcept>

#include "probebake/formats/input_limits.h"

namespace probebake::cli {
namespace {

// "[4..16777216]" for --help.
std::string RangeText(double lo, double hi) {
  const std::string t = LimitText({lo, hi});  // "must be between LO and HI"
  const size_t from = t.find("between ") + 8, sep = t.find(" and ");
  return "[" + t.substr(from, sep - from) + ".." + t.substr(sep + 5) + "]";
}

CLI::Validator NumberCheck(double lo, double hi, bool zeroToo) {
  const SettingLimit limit{lo, hi};
  const std::string text = (zeroToo ? "must be 0 or " : "") + LimitText(limit).substr(zeroToo ? 8 : 0);
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        double v;
        try {
          size_t used = 0;
          v = std::stod(value, &used);
          if (used != value.size()) throw std::invalid_argument(value);
        } catch (const std::exception&) {
          return "'" + value + "' is not a number";
        }
        if ((zeroToo && v == 0) || WithinLimit(v, limit)) return "";
        return value + " " + text;
      },
      (zeroToo ? "0|" : "") + RangeText(lo, hi), "RANGE");
}

}  // namespace

CLI::Validator Between(double lo, double hi) { return NumberCheck(lo, hi, false); }
CLI::Validator ZeroOrBetween(double lo, double hi) { return NumberCheck(lo, hi, true); }
CLI::Validator Within(const SettingLimit& limit) { return NumberCheck(limit.lo, limit.hi, false); }

void AddCommonFlags(CLI::App& sub, CommonFlags& flags, bool withJson) {
  sub.add_flag("-q,--quiet", flags.quiet, "Print nothing but errors");
  sub.add_flag("-v,--verbose", flags.verbose, "Print more detail on stderr");
  sub.add_option("-j,--threads", flags.threads, "Worker threads (0 = all cores)")->capture_default_str()->check(Between(0, 4096));
  if (withJson) sub.add_flag("--json", flags.json, "Print the result as one JSON object on stdout");
  sub.add_option_function<uint64_t>(
         "--max-pixels", [](const uint64_t& n) { SetMaxPixels(n); },
         "Most texels one input file may decode to, over faces and mips (default 2^27 = " + std::to_string(kDefaultMaxPixels) +
             ", or $PROBEBAKE_MAX_PIXELS)")
      ->check(Between(1, 1.8e19));
}

std::shared_ptr<void> LimitThreads(int threads) {
  if (threads <= 0) return nullptr;
  return std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
}

void WarnHalfClamps(const std::string& command, const CommonFlags& flags) {
  if (const size_t n = TakeHalfClampCount())
    Warn(command,
         std::to_string(n) + " texel values above 65504, the largest half float, were written as 65504 instead of Inf " +
             "(a 32-bit format keeps them: --format float or rgba32f)",
         flags);
}

void Warn(const std::string& command, const std::string& what, const CommonFlags& flags) {
  if (!flags.quiet) std::cerr << "probebake " << command << ": warning: " << what << "\n";
}

}  // namespace probebake::cli
