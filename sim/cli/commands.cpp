#include "sim/cli/commands.hpp"

namespace vireloc::cli {

// One declaration and one table row per subcommand; each defined in <name>_command.cpp.
// (declarations go here)
int RunRunCommand(const Args& args);
int RunRenderCommand(const Args& args);
int RunPlanCommand(const Args& args);

const std::vector<Command>& AllCommands() {
  static const std::vector<Command> commands = {
      // (rows go here)
      {"run", "run one scenario headless: map, relocalize, evaluate, report", RunRunCommand},
      {"render", "render every sensor of a rig from one pose in a scene", RunRenderCommand},
      {"plan", "plan a mapping path (lane, key points, coverage) on a grid map", RunPlanCommand},
  };
  return commands;
}

}  // namespace vireloc::cli
