#include "sim/cli/commands.hpp"

namespace vireloc::cli {

// One declaration and one table row per subcommand; each defined in <name>_command.cpp.
// (declarations go here)
int RunVocabCommand(const Args& args);
int RunMapCommand(const Args& args);
int RunRelocalizeCommand(const Args& args);
int RunRunCommand(const Args& args);
int RunSweepCommand(const Args& args);
int RunRenderCommand(const Args& args);
int RunPlanCommand(const Args& args);
int RunInspectCommand(const Args& args);
int RunSceneCommand(const Args& args);
int RunCredibilityCommand(const Args& args);

const std::vector<Command>& AllCommands() {
  static const std::vector<Command> commands = {
      // (rows go here)
      {"vocab", "train an ORB vocabulary from folders of photographs", RunVocabCommand},
      {"map", "build a visual map from timestamped images and TUM poses", RunMapCommand},
      {"relocalize", "rank pose guesses for one image against a visual map (JSON)",
       RunRelocalizeCommand},
      {"run", "run one scenario headless: map, relocalize, evaluate, report", RunRunCommand},
      {"sweep", "run a scenario over the cross product of varied values (sweep.csv, sweep.html)",
       RunSweepCommand},
      {"render", "render every sensor of a rig from one pose in a scene", RunRenderCommand},
      {"plan", "plan a mapping path (lane, key points, coverage) on a grid map", RunPlanCommand},
      {"inspect", "print what a visual map holds: keyframes per camera, sections, objects (JSON)",
       RunInspectCommand},
      {"scene", "generate a seeded office, lab or warehouse scene file", RunSceneCommand},
      {"credibility", "fit or check the guess credibility model on runs' guesses.csv",
       RunCredibilityCommand},
  };
  return commands;
}

}  // namespace vireloc::cli
