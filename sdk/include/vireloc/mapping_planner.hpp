// Mapping-path planning on a navigation grid map (the paper's autonomous mapping):
//   lane/corridor      start -> goal through the free corridor,
//   key points         through user key points in order (optionally a reversed round),
//   complete coverage  boustrophedon decomposition + back-and-forth sweeps.
// All paths are collision-free against the inflated map (robot radius), every free-space
// connection is planned with OMPL and checked on the fine grid, and an optional spin in
// place is inserted every N metres. Producing the grid map (from LiDAR) is not done here.
//
// Determinism: the same map, options and seed give the same path. OMPL draws its seeds
// from one process-global generator (ompl::RNG::setSeed); each planning call reseeds it
// before every OMPL query and stops planners on an iteration count, never on wall time.
// OMPL's console output is silenced (a process-global OMPL setting) since library code
// must not print.
// Thread-safety: because of that global OMPL generator, do not run planning calls of
// any MappingPlanner concurrently; const accessors (map, IsSafe, ClearanceAt) are safe.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/grid_map.hpp"
#include "vireloc/mapping_path.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

// Size limits. Inputs beyond them are refused at once with an error naming the limit,
// instead of planning for minutes or running out of memory: planning holds about 24
// bytes per map cell (a 20000 x 20000 grid took 9.6 GB), and each key point and sweep
// line is planned on its own.
inline constexpr long long kMaxPlanningCells = 25'000'000;  // ~600 MB; 250 x 250 m at 5 cm
inline constexpr std::size_t kMaxKeyPoints = 1000;
inline constexpr double kMaxCoverageLanes = 10'000;  // the map's larger side / spacing_m

struct MappingPlannerOptions {
  double robot_radius_m = 0.3;        // no pose comes closer to an obstacle cell centre
  double inflation_decay_m = 0.5;     // cost beyond the radius: exp(-(d - radius) / decay)
  bool unknown_is_obstacle = true;    // unknown cells block like occupied ones
  double pose_spacing_m = 0.25;       // poses are at most this far apart
  double spin_every_m = 0.0;          // > 0: spin in place after every this many metres
  std::uint32_t seed = 1;             // OMPL seed (0 is mapped to 1 as OMPL requires)
  int ompl_iterations = 2500;         // RRT* iterations for lane / key-point legs
  int ompl_connect_iterations = 20000;  // RRT-Connect iteration cap for coverage transits
  double clearance_weight = 2.0;      // weight of the inflation cost against path length
  double coverage_radius_m = 0.75;    // metrics radius for lane and key-point paths
};

// Checks ranges (radius > 0, spacing > 0, iterations > 0, ...); message names the field.
Status ValidateMappingPlannerOptions(const MappingPlannerOptions& options);

struct CoverageOptions {
  double spacing_m = 1.0;            // distance between sweep lines (the paper's parameter)
  double coverage_radius_m = 0.0;    // metrics radius; 0 = spacing / 2
  std::optional<Eigen::Vector2d> start_W;  // where the robot starts; default: first cell
  // Decomposition grid cell; 0 = min(spacing / 4, 0.25 m). Collisions are always checked
  // on the map's own cells.
  double decomposition_cell_m = 0.0;
};

class MappingPlanner {
 public:
  // Builds the inflation layer (distance transform). Errors: invalid map or options, a
  // map of more than kMaxPlanningCells cells.
  static Result<MappingPlanner> Create(const GridMap& map, const MappingPlannerOptions& options);
  ~MappingPlanner();
  MappingPlanner(MappingPlanner&&) noexcept;
  MappingPlanner& operator=(MappingPlanner&&) noexcept;

  // Start -> goal (metres in W). Errors: start or goal outside the map or in the inflated
  // obstacles, goal unreachable (different free component), no path within the budget.
  Result<MappingPath> PlanLane(const Eigen::Vector2d& from_W, const Eigen::Vector2d& to_W) const;

  // Key points in driving order (metres in W); points in the inflation layer are moved to
  // the nearest safe cell (reported in keypoint_adjustments). With reversed_round the
  // path then drives the points back in reverse order. Errors: fewer than 2 or more than
  // kMaxKeyPoints points, a point with no safe cell within 2 m, an unreachable leg.
  Result<MappingPath> PlanKeyPoints(const std::vector<Eigen::Vector2d>& keypoints_W,
                                    bool reversed_round = false) const;

  // Complete coverage of the free space reachable from the start. Errors: bad options,
  // more than kMaxCoverageLanes sweep lines across the map, start in an obstacle, no free
  // space. Cells not reachable are skipped (noted).
  Result<MappingPath> PlanCoverage(const CoverageOptions& options) const;

  // Metrics of any path on this map (compute_time_ms left 0).
  PathMetrics Evaluate(const MappingPath& path, double coverage_radius_m) const;

  const GridMap& map() const;
  const MappingPlannerOptions& options() const;
  // True if p_W is inside the map with clearance >= robot radius.
  bool IsSafe(const Eigen::Vector2d& p_W) const;
  // Distance from p_W's cell to the nearest obstacle cell, metres (0 outside the map).
  double ClearanceAt(const Eigen::Vector2d& p_W) const;

  // PNG picture: free white, unknown grey, obstacles black, inflated band red, path blue
  // (spins as green dots, start green, end red). One pixel per cell, at least 800 px wide.
  Status SavePicture(const MappingPath& path, const std::string& png_path) const;

 private:
  struct Impl;
  explicit MappingPlanner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Reads {"keypoints": [{"x": 1.0, "y": 2.0}, ...]} (metres in W). Strict: unknown keys,
// non-numeric or non-finite values and fewer than 2 points are errors naming the file
// and the index.
Result<std::vector<Eigen::Vector2d>> LoadKeyPointsJson(const std::string& json_path);

// One call for callers that pick the planner by name (the scenario runner's
// `mapping.path: {planner: coverage, spacing_m: 1.5}`, the CLI). To cover a scene's grid
// map: auto map = LoadGridMap("lidar_map.yaml"); request.planner = kCoverage;
// request.coverage.spacing_m = 1.5; PlanMappingPath(*map, {}, request) — or
// `vireloc plan lidar_map.yaml --mode coverage --spacing 1.5 --out path.json`.
enum class MappingPlannerKind { kLane, kKeyPoints, kCoverage };
struct MappingPathRequest {
  MappingPlannerKind planner = MappingPlannerKind::kCoverage;
  std::optional<Eigen::Vector2d> from_W;  // lane start (required); coverage start if
                                          // coverage.start_W is unset
  Eigen::Vector2d to_W = Eigen::Vector2d::Zero();  // lane goal
  std::vector<Eigen::Vector2d> keypoints_W;          // key-point planner
  bool reversed_round = false;
  CoverageOptions coverage;                          // coverage planner
};
// Parses "lane" | "keypoints" | "coverage".
Result<MappingPlannerKind> ParseMappingPlannerKind(const std::string& name);
Result<MappingPath> PlanMappingPath(const GridMap& map, const MappingPlannerOptions& options,
                                    const MappingPathRequest& request);

}  // namespace vireloc
