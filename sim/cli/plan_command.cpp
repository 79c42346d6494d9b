// `vireloc plan GRID.yaml --mode lane|keypoints|coverage ... --out PATH.json`: plans a
// mapping path on a map_server grid map and writes PATH.json and PATH.png beside it.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/cli/commands.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc::cli {
namespace {

void PrintPlanUsage() {
  std::fprintf(stderr,
               "usage: vireloc plan GRID.yaml --mode lane|keypoints|coverage --out PATH.json\n"
               "  [--from X,Y] [--to X,Y]     lane start/goal (coverage: optional start), metres\n"
               "  [--keypoints K.json] [--reverse]  key points; --reverse adds the reversed round\n"
               "  [--spacing M]               coverage line spacing (default 1.0)\n"
               "  [--robot-radius M]          default 0.3\n"
               "  [--spin-every M]            spin in place every M metres (default off)\n"
               "  [--seed N]                  OMPL seed (default 1)\n");
}

bool ParseDouble(const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

bool ParsePoint(const std::string& text, Eigen::Vector2d* out) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) return false;
  double x = 0, y = 0;
  if (!ParseDouble(text.substr(0, comma), &x) || !ParseDouble(text.substr(comma + 1), &y)) return false;
  *out = Eigen::Vector2d(x, y);
  return true;
}

struct PlanArgs {
  std::string grid_yaml, mode, keypoints_json, out_json;
  bool has_to = false;
  MappingPlannerOptions options;
  MappingPathRequest request;
};

int BadArg(const std::string& message) {
  std::fprintf(stderr, "vireloc plan: %s\n", message.c_str());
  PrintPlanUsage();
  return 2;
}

// Returns 0 when parsed, else the exit code.
int ParseArgs(const Args& args, PlanArgs* out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      PrintPlanUsage();
      return -1;
    }
    if (a == "--reverse") {
      out->request.reversed_round = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      if (!out->grid_yaml.empty()) return BadArg("unexpected argument '" + a + "'");
      out->grid_yaml = a;
      continue;
    }
    if (i + 1 >= args.size()) return BadArg(a + ": missing value");
    const std::string& v = args[++i];
    double number = 0;
    if (a == "--mode") {
      out->mode = v;
    } else if (a == "--out") {
      out->out_json = v;
    } else if (a == "--keypoints") {
      out->keypoints_json = v;
    } else if (a == "--from") {
      Eigen::Vector2d from_W;
      if (!ParsePoint(v, &from_W)) return BadArg("--from " + v + ": expected X,Y");
      out->request.from_W = from_W;
    } else if (a == "--to") {
      if (!ParsePoint(v, &out->request.to_W)) return BadArg("--to " + v + ": expected X,Y");
      out->has_to = true;
    } else if (a == "--seed") {
      if (!ParseDouble(v, &number) || number < 0 || number > 4294967295.0 || number != std::floor(number)) {
        return BadArg("--seed " + v + ": expected a non-negative integer");
      }
      out->options.seed = static_cast<std::uint32_t>(number);
    } else if (a == "--spacing" || a == "--robot-radius" || a == "--spin-every") {
      if (!ParseDouble(v, &number)) return BadArg(a + " " + v + ": expected a number");
      if (a == "--spacing") out->request.coverage.spacing_m = number;
      if (a == "--robot-radius") out->options.robot_radius_m = number;
      if (a == "--spin-every") out->options.spin_every_m = number;
    } else {
      return BadArg("unknown option '" + a + "'");
    }
  }
  if (out->grid_yaml.empty()) return BadArg("missing GRID.yaml");
  if (out->out_json.empty()) return BadArg("missing --out PATH.json");
  return 0;
}

}  // namespace

int RunPlanCommand(const Args& args) {
  PlanArgs plan;
  if (const int code = ParseArgs(args, &plan); code != 0) return code < 0 ? 0 : code;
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
