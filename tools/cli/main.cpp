// `wimu`: the host command line of the WIMU altimeter. Every sub-command lives in its own file
// under tools/commands/ and registers itself (tools/cli/command_registry.hpp).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "tools/cli/command_registry.hpp"

namespace {

int run_wimu(int argc, char** argv) {
  CLI::App app{"wimu: host tools for the WIMU barometric altimeter (simulate, decode, replay, "
               "identify, design, evaluate)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string{WIMU_VERSION_STRING});

  auto commands = wimu::tools::command_registry();
  // Registration order follows static initialisation, which is unspecified: sort for --help.
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return std::string{a.name} < b.name; });
  std::map<CLI::App*, std::pair<std::string, wimu::tools::CommandRun>> runs;
  for (const auto& info : commands) {
    // Command identifiers use '_' where the command line uses '-' (can_dump -> can-dump).
    std::string name{info.name};
    std::replace(name.begin(), name.end(), '_', '-');
    CLI::App* sub = app.add_subcommand(name, info.description);
    runs[sub] = {name, info.setup(*sub)};
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (auto& [sub, entry] : runs) {
    if (sub->parsed()) {
      try {
        return entry.second();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "wimu %s: %s\n", entry.first.c_str(), e.what());
        return 1;
      }
    }
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_wimu(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wimu: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "wimu: unexpected error\n");
  }
  return 1;
}
