// Sub-commands of the `wimu` executable register themselves, one file each in tools/commands/,
// so adding a command never touches a shared list.
//
//   WIMU_COMMAND(altitude, "ISA pressure altitude from the firmware's fixed-point code",
//                [](CLI::App& cmd) -> wimu::tools::CommandRun {
//                  auto opt = std::make_shared<Options>();
//                  cmd.add_option("--pressure-pa", opt->pressure_pa)->required();
//                  return [opt] { return run(*opt); };
//                });
//
// A run function returns the exit status. Bad input is reported by throwing wimu::tools::Error
// (or any std::exception): main prints "wimu <command>: <message>" on one line and exits 1.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace wimu::tools {

using CommandRun = std::function<int()>;
using CommandSetup = CommandRun (*)(CLI::App& command);

struct CommandInfo {
  const char* name;
  const char* description;
  CommandSetup setup;
};

// A user-facing error: bad input file, bad option value, failed device. One line, no trace.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<CommandInfo>& command_registry();

struct CommandRegistration {
  CommandRegistration(const char* name, const char* description, CommandSetup setup);
};

}  // namespace wimu::tools

#define WIMU_COMMAND(ident, description, ...)                                       \
  static const ::wimu::tools::CommandRegistration wimu_command_registration_##ident{ \
      #ident, description, __VA_ARGS__}
