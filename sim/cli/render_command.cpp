// `vireloc render SCENE.yaml --pose X,Y,YAW_DEG [--rig RIG] [--lighting NAME]
//  [--seed N] --out DIR`: renders every sensor of a rig from one robot pose and
// writes the files sim/rig/capture_files.hpp describes plus DIR/render.json (poses
// and intrinsics), listing the written paths on stdout. Exit 0 on success, 2 on bad
// input (the message names file and field), 1 when rendering or writing fails.
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <sstream>
#include <string>

#include "sim/cli/commands.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/rig/snapshot_render.hpp"

namespace vireloc::cli {
namespace {

void PrintRenderUsage() {
  std::fprintf(stderr,
               "usage: vireloc render SCENE.yaml --pose X,Y,YAW_DEG [--rig RIG.yaml]\n"
               "                      [--lighting day|evening|night_lamps|dark] [--seed N]\n"
               "                      --out DIR\n"
               "  default rig: %s\n",
               sim::kDefaultRigPath);
}

int BadInput(const std::string& message) {
  std::fprintf(stderr, "vireloc render: %s\n", message.c_str());
  return 2;
}

bool ParseDouble(const std::string& text, double& value) {
  std::istringstream in(text);
  in >> value;
  return in && in.eof() && std::isfinite(value);
}

// "X,Y,YAW_DEG" -> three numbers.
std::optional<std::string> ParsePose(const std::string& text, sim::SnapshotRequest& args) {
  std::stringstream in(text);
  std::string part;
  double values[3];
  int count = 0;
  while (std::getline(in, part, ',')) {
    if (count == 3 || !ParseDouble(part, values[count])) {
      return "--pose = " + text + ": must be X,Y,YAW_DEG (three numbers, metres and degrees)";
    }
    ++count;
  }
  if (count != 3) return "--pose = " + text + ": must be X,Y,YAW_DEG (three numbers)";
  args.x_m = values[0];
  args.y_m = values[1];
  args.yaw_deg = values[2];
  return std::nullopt;
}

std::optional<std::string> ParseArgs(const Args& argv, sim::SnapshotRequest& args) {
  bool have_pose = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& flag = argv[i];
    if (flag.rfind("--", 0) != 0) {
      if (!args.scene_path.empty()) return "unexpected argument '" + flag + "'";
      args.scene_path = flag;
      continue;
    }
    if (i + 1 >= argv.size()) return flag + ": needs a value";
    const std::string& value = argv[++i];
    if (flag == "--pose") {
      if (auto error = ParsePose(value, args)) return error;
      have_pose = true;
    } else if (flag == "--rig") {
      args.rig_path = value;
    } else if (flag == "--lighting") {
      args.lighting = value;
    } else if (flag == "--seed") {
      std::size_t used = 0;
      try {
        args.seed = std::stoull(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != value.size() || value.empty() || value[0] == '-') {
        return "--seed = " + value + ": must be a non-negative integer";
      }
    } else if (flag == "--out") {
      args.out_dir = value;
    } else {
      return "unknown option '" + flag + "'";
    }
  }
  if (args.scene_path.empty()) return "missing SCENE.yaml";
  if (!have_pose) return "missing --pose X,Y,YAW_DEG";
  if (args.out_dir.empty()) return "missing --out DIR";
  return std::nullopt;
}

}  // namespace

int RunRenderCommand(const Args& argv) {
  if (WantsHelp(argv)) {
    PrintRenderUsage();
    return 0;
  }
  sim::SnapshotRequest request;
  if (auto error = ParseArgs(argv, request)) {
    PrintRenderUsage();
    return BadInput(*error);
  }
  const sim::SnapshotOutcome outcome = sim::RenderSnapshot(
      request, [](const std::string& note) { std::fprintf(stderr, "render: %s\n", note.c_str()); });
  if (outcome.exit_code != 0) {
    std::fprintf(stderr, "vireloc render: %s\n", outcome.message.c_str());
    return outcome.exit_code;
  }
  for (const std::string& file : outcome.files) std::printf("%s\n", file.c_str());
  return 0;
}

}  // namespace vireloc::cli
