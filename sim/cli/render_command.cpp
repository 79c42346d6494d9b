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

#include "sim/cli/cli_app.hpp"
#include "sim/cli/cli_inputs.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/rig/snapshot_render.hpp"

namespace vireloc::cli {

int RunRenderCommand(const Args& args) {
  sim::SnapshotRequest request;
  std::string pose;
  CLI::App app("Render every sensor of a rig from one pose in a scene.", "vireloc render");
  app.option_defaults()->always_capture_default();
  app.add_option("SCENE", request.scene_path, "the scene file (YAML)")->required();
  app.add_option("--pose", pose, "X,Y,YAW_DEG: the robot base in the scene, metres and degrees")
      ->required();
  app.add_option("--rig", request.rig_path,
                 std::string("the sensor rig (default: ") + sim::kDefaultRigPath + ")");
  app.add_option("--lighting", request.lighting, "day, evening, night_lamps or dark");
  app.add_option("--seed", request.seed, "sensor noise seed");
  app.add_option("--out", request.out_dir, "the output folder")->required();
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
  auto xy_yaw =
      ParseNumberList("--pose", pose, 3, "must be X,Y,YAW_DEG (three numbers, metres and degrees)");
  if (!xy_yaw.ok()) return BadInput(app, xy_yaw.message());
  request.x_m = (*xy_yaw)[0];
  request.y_m = (*xy_yaw)[1];
  request.yaw_deg = (*xy_yaw)[2];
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
