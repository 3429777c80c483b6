#pragma once
// What every subcommand shares: how it is registered, the flags spelled the same everywhere,
// and how messages reach the user. Results go to stdout; warnings and progress to stderr.
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>

#include "probebake/formats/bake_limits.h"

namespace probebake::cli {

struct CommonFlags {
  bool quiet = false;
  bool verbose = false;
  bool json = false;
  int threads = 0;  // 0 = all cores
};

// A subcommand adds itself to the app and returns the action to run once parsing succeeded.
using Action = std::function<int()>;
struct Command {
  CLI::App* app;
  Action run;
};

Command RegisterConvert(CLI::App& app);
Command RegisterInfo(CLI::App& app);
Command RegisterSh(CLI::App& app);
Command RegisterProbes(CLI::App& app);
Command RegisterPrefilter(CLI::App& app);
Command RegisterCapture(CLI::App& app);
Command RegisterMerge(CLI::App& app);

// -q/--quiet, -v/--verbose, -j/--threads and, when `json` is set, --json.
void AddCommonFlags(CLI::App& sub, CommonFlags& flags, bool withJson);

// CLI11 checks of a number flag with one clear line ("--rays: 0 must be between 4 and 16777216");
// NaN and Inf never pass. A failed check is a usage error (exit 2).
CLI::Validator Between(double lo, double hi);
CLI::Validator ZeroOrBetween(double lo, double hi);  // 0 means "the default"
CLI::Validator Within(const SettingLimit& limit);    // formats/bake_limits.h

// Caps the worker threads for the life of the returned object (0 = all cores).
std::shared_ptr<void> LimitThreads(int threads);

// "probebake <command>: warning: <what>" on stderr, unless quiet.
void Warn(const std::string& command, const std::string& what, const CommonFlags& flags);
// The warning for values the half-float writers clamped to 65504 (formats/half_float.h), if any.
void WarnHalfClamps(const std::string& command, const CommonFlags& flags);

}  // namespace probebake::cli
