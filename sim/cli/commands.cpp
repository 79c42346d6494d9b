#include "sim/cli/commands.hpp"

namespace vireloc::cli {

// One declaration and one table row per subcommand; each defined in <name>_command.cpp.
// (declarations go here)

const std::vector<Command>& AllCommands() {
  static const std::vector<Command> commands = {
      // (rows go here)
  };
  return commands;
}

}  // namespace vireloc::cli
