// probebake: bakes light probes and environment maps for game engines.
// The one try/catch: library errors print "probebake <command>: error: <what>" and exit 1,
// usage errors exit 2, success and --help exit 0.
#include <iostream>
#include <memory>

#include "bake/command.h"
#include "bake/forward.h"
#include "core/error.h"
#include "formats/atomic_file.h"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace probebake;
  InstallTemporaryFileCleanup();
  cli::RememberArguments(argc, argv);
  CLI::App app{"probebake: bake light probes and environment maps for game engines"};
  app.name("probebake");
  app.set_version_flag("--version", std::string("probebake ") + PROBEBAKE_VERSION);
  app.require_subcommand(0, 1);
  app.footer("Run 'probebake help COMMAND' or 'probebake COMMAND --help' for a command's options.\n"
             "Manual: man probebake");

  std::vector<cli::Command> commands = {cli::RegisterConvert(app), cli::RegisterInfo(app), cli::RegisterSh(app), cli::RegisterProbes(app), cli::RegisterPrefilter(app), cli::RegisterCapture(app)};

  std::string helpTopic;
  CLI::App* help = app.add_subcommand("help", "Show the options of a command");
  help->add_option("command", helpTopic, "The command to describe");

  std::string current = "";
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::Success& e) {
      return app.exit(e);  // --version
    } catch (const CLI::ParseError& e) {
      std::string where = "probebake";
      for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
      std::cerr << where << ": error: " << e.what() << "\n"
                << "Run '" << where << " --help' for usage.\n";
      return kExitUsage;
    }
    if (help->parsed()) {
      if (helpTopic.empty()) {
        std::cout << app.help();
        return 0;
      }
      for (const auto& c : commands)
        if (c.app->get_name() == helpTopic) {
          std::cout << c.app->help("probebake");
          return 0;
        }
      std::cerr << "probebake help: error: unknown command '" << helpTopic << "'\n";
      return kExitUsage;
    }
    for (const auto& c : commands)
      if (c.app->parsed()) {
        current = c.app->get_name();
        return c.run();
      }
    std::cout << app.help();
    return argc > 1 ? kExitUsage : 0;
  } catch (const UsageError& e) {
    std::cerr << "probebake" << (current.empty() ? "" : " " + current) << ": error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "probebake" << (current.empty() ? "" : " " + current) << ": error: " << e.what() << "\n";
    return kExitFailure;
  }
}
