#include "sim/cli/commands.hpp"

namespace vireloc::cli {

// One declaration and one table row per subcommand; each defined in <name>_command.cpp.
// (declarations go here)
int RunPlanCommand(const Args& args);

const std::vector<Command>& AllCommands() {
  static const std::vector<Command> commands = {
      // (rows go here)
      {"plan", "plan a mapping path (lane, key points, coverage) on a grid map", RunPlanCommand},
  };
  return commands;
}

}  // namespace vireloc::cli
