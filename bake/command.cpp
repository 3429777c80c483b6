#include "bake/command.h"

#include <tbb/global_control.h>

#include <iostream>

#include "formats/input_limits.h"

namespace probebake::cli {

void AddCommonFlags(CLI::App& sub, CommonFlags& flags, bool withJson) {
  sub.add_flag("-q,--quiet", flags.quiet, "Print nothing but errors");
  sub.add_flag("-v,--verbose", flags.verbose, "Print more detail on stderr");
  sub.add_option("-j,--threads", flags.threads, "Worker threads (0 = all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  if (withJson) sub.add_flag("--json", flags.json, "Print the result as one JSON object on stdout");
  sub.add_option_function<uint64_t>("--max-pixels", [](const uint64_t& n) { SetMaxPixels(n); },
                                    "Most texels one input file may decode to, over faces and mips (default 2^27 = " +
                                        std::to_string(kDefaultMaxPixels) + ", or $PROBEBAKE_MAX_PIXELS)")
      ->check(CLI::PositiveNumber);
}

std::shared_ptr<void> LimitThreads(int threads) {
  if (threads <= 0) return nullptr;
  return std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
}

void Warn(const std::string& command, const std::string& what, const CommonFlags& flags) {
  if (!flags.quiet) std::cerr << "probebake " << command << ": warning: " << what << "\n";
}

}  // namespace probebake::cli
