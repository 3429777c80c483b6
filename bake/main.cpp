// probebake: bakes light probes and environment maps for game engines.
// The one try/catch: library errors print "probebake <command>: error: <what>" and exit 1,
// usage errors exit 2, success and --help exit 0. What was printed must have reached stdout: a
// failed write there (a full disk, /dev/full) is a failure too.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>

#include "bake/command.h"
#include "bake/forward.h"
#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// Flushes stdout and turns a failed write into exit 1 with a message.
int FlushStandardOutput(const std::string& command, int code) {
  std::cout.flush();
  const bool failed = std::cout.fail() || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return code;
  const int why = errno;
  std::cerr << "probebake" << (command.empty() ? "" : " " + command) << ": error: cannot write to standard output"
            << (why ? std::string(": ") + std::strerror(why) : std::string()) << "\n";
  return code ? code : kExitFailure;
}

}  // namespace

// What can still escape is std::bad_alloc while the command tables are built or an error is printed, and
// CLI11's errors for a badly declared option (a programming error): std::terminate is the answer to both.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  using namespace probebake;
  std::string current;
  const auto finish = [&current](int code) { return FlushStandardOutput(current, code); };
  InstallTemporaryFileCleanup();
  cli::RememberArguments(argc, argv);
  CLI::App app{"probebake: bake light probes and environment maps for game engines"};
  app.name("probebake");
  app.set_version_flag("--version", std::string("probebake ") + PROBEBAKE_VERSION);
  app.require_subcommand(0, 1);
  app.footer(
      "Run 'probebake help COMMAND' or 'probebake COMMAND --help' for a command's options.\n"
      "Manual: man probebake");

  std::vector<cli::Command> commands = {cli::RegisterConvert(app),   cli::RegisterInfo(app),    cli::RegisterSh(app),   cli::RegisterProbes(app),
                                        cli::RegisterPrefilter(app), cli::RegisterCapture(app), cli::RegisterMerge(app)};

  std::string helpTopic;
  CLI::App* help = app.add_subcommand("help", "Show the options of a command");
  help->add_option("command", helpTopic, "The command to describe");

  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return finish(app.exit(e));
    } catch (const CLI::CallForAllHelp& e) {
      return finish(app.exit(e));
    } catch (const CLI::Success& e) {
      return finish(app.exit(e));  // --version
    } catch (const CLI::ParseError& e) {
      std::string where = "probebake";
      for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
      std::cerr << where << ": error: " << e.what() << "\n"
                << "Run '" << where << " --help' for usage.\n";
      return finish(kExitUsage);
    }
    if (help->parsed()) {
      if (helpTopic.empty()) {
        std::cout << app.help();
        return finish(0);
      }
      for (const auto& c : commands)
        if (c.app->get_name() == helpTopic) {
          std::cout << c.app->help("probebake");
          return finish(0);
        }
      std::cerr << "probebake help: error: unknown command '" << helpTopic << "'\n";
      return finish(kExitUsage);
    }
    for (const auto& c : commands)
      if (c.app->parsed()) {
        current = c.app->get_name();
        return finish(c.run());
      }
    std::cout << app.help();
    return finish(argc > 1 ? kExitUsage : 0);
  } catch (const UsageError& e) {
    std::cerr << "probebake" << (current.empty() ? "" : " " + current) << ": error: " << NameOutputsNotTemporaries(e.what()) << "\n";
    return finish(kExitUsage);
  } catch (const std::exception& e) {
    std::cerr << "probebake" << (current.empty() ? "" : " " + current) << ": error: " << NameOutputsNotTemporaries(e.what()) << "\n";
    return finish(kExitFailure);
  }
}
