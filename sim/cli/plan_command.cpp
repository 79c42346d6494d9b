// `vireloc plan GRID.yaml --mode lane|keypoints|coverage ... --out PATH.json`: plans a
// mapping path on a map_server grid map and writes PATH.json and PATH.png beside it.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/cli/cli_app.hpp"
#include "sim/cli/cli_inputs.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc::cli {
namespace {

struct PlanArgs {
  std::string grid_yaml, mode, keypoints_json, out_json;
  bool has_to = false;
  MappingPlannerOptions options;
  MappingPathRequest request;
};

// Parses the arguments: nullopt to go on, or the exit code.
std::optional<int> ParsePlanArgs(CLI::App& app, const Args& args, PlanArgs* out) {
  std::string from, to;
  app.add_option("GRID", out->grid_yaml, "the grid map (ROS map_server YAML)")->required();
  app.add_option("--mode", out->mode, "lane, keypoints or coverage")->required();
  app.add_option("--out", out->out_json, "the path file to write (PATH.json; PATH.png beside it)")
      ->required();
  app.add_option("--from", from, "X,Y: lane start (coverage: optional start), metres");
  app.add_option("--to", to, "X,Y: lane goal, metres");
  app.add_option("--keypoints", out->keypoints_json, "key points JSON (--mode keypoints)");
  app.add_flag("--reverse", out->request.reversed_round, "key points: add the reversed round");
  app.add_option("--spacing", out->request.coverage.spacing_m, "coverage line spacing, metres")
      ->check(NumberAbove(0, false));
  app.add_option("--robot-radius", out->options.robot_radius_m, "metres")
      ->check(NumberAbove(0, false));
  app.add_option("--spin-every", out->options.spin_every_m,
                 "spin in place every this many metres (0: off)")
      ->check(NumberAbove(0, true));
  app.add_option("--seed", out->options.seed, "OMPL seed");
  if (auto exit_code = ParseArgs(app, args)) return exit_code;
  const std::string point_rule = "must be X,Y (two numbers, metres)";
  if (!from.empty()) {
    auto xy = ParseNumberList("--from", from, 2, point_rule);
    if (!xy.ok()) return BadInput(app, xy.message());
    out->request.from_W = Eigen::Vector2d((*xy)[0], (*xy)[1]);
  }
  if (!to.empty()) {
    auto xy = ParseNumberList("--to", to, 2, point_rule);
    if (!xy.ok()) return BadInput(app, xy.message());
    out->request.to_W = Eigen::Vector2d((*xy)[0], (*xy)[1]);
    out->has_to = true;
  }
  return std::nullopt;
}

}  // namespace

int RunPlanCommand(const Args& args) {
  PlanArgs plan;
  CLI::App app("Plan a mapping path (lane, key points, coverage) on a grid map.", "vireloc plan");
  app.option_defaults()->always_capture_default();
  if (auto exit_code = ParsePlanArgs(app, args, &plan)) return *exit_code;
  const auto BadArg = [&app](const std::string& message) { return BadInput(app, message); };
  auto kind = ParseMappingPlannerKind(plan.mode);
  if (!kind.ok()) return BadArg("--mode: " + kind.message());
  plan.request.planner = *kind;
  if (*kind == MappingPlannerKind::kLane && (!plan.request.from_W || !plan.has_to)) {
    return BadArg("--mode lane needs --from X,Y and --to X,Y");
  }
  if (*kind == MappingPlannerKind::kKeyPoints) {
    if (plan.keypoints_json.empty()) return BadArg("--mode keypoints needs --keypoints K.json");
    auto keypoints = LoadKeyPointsJson(plan.keypoints_json);
    if (!keypoints.ok()) return BadArg(keypoints.message());
    plan.request.keypoints_W = *keypoints;
  }
  auto map = LoadGridMap(plan.grid_yaml);
  if (!map.ok()) return BadArg(map.message());
  if (Status s = ValidateMappingPlannerOptions(plan.options); !s.ok()) return BadArg(s.message());
  auto planner = MappingPlanner::Create(*map, plan.options);
  if (!planner.ok()) return BadArg(planner.message());
  Result<MappingPath> path = Status::Error("not planned");
  switch (*kind) {
    case MappingPlannerKind::kLane:
      path = planner->PlanLane(*plan.request.from_W, plan.request.to_W);
      break;
    case MappingPlannerKind::kKeyPoints:
      path = planner->PlanKeyPoints(plan.request.keypoints_W, plan.request.reversed_round);
      break;
    case MappingPlannerKind::kCoverage:
      plan.request.coverage.start_W = plan.request.from_W;
      path = planner->PlanCoverage(plan.request.coverage);
      break;
  }
  if (!path.ok()) {
    std::fprintf(stderr, "vireloc plan: %s: %s\n", plan.grid_yaml.c_str(), path.message().c_str());
    return 1;
  }
  const std::string png = std::filesystem::path(plan.out_json).replace_extension(".png").string();
  if (Status s = SaveMappingPathJson(*path, plan.out_json); !s.ok()) return BadArg(s.message());
  if (Status s = planner->SavePicture(*path, png); !s.ok()) return BadArg(s.message());
  const PathMetrics& m = path->metrics;
  std::fprintf(stderr,
               "vireloc plan: %zu poses, %.1f m, %d turns, coverage %.1f%% (radius %.2f m), "
               "min clearance %.2f m, %.0f ms -> %s, %s\n",
               path->poses.size(), m.length_m, m.turns, 100.0 * m.coverage_fraction,
               m.coverage_radius_m, m.min_clearance_m, m.compute_time_ms, plan.out_json.c_str(),
               png.c_str());
  for (const auto& note : path->notes) std::fprintf(stderr, "  note: %s\n", note.c_str());
  return 0;
}

}  // namespace vireloc::cli
