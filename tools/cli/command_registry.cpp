#include "tools/cli/command_registry.hpp"

namespace wimu::tools {

std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> registry;  // function-local: safe across static init order
  return registry;
}

CommandRegistration::CommandRegistration(const char* name, const char* description,
                                         CommandSetup setup) {
  command_registry().push_back(CommandInfo{name, description, setup});
}

}  // namespace wimu::tools
