// The output of the mapping-path planners: a path of robot poses X_WB on the floor plane,
// cut into segments that each say why they exist, plus the path's quality metrics.
// Planning itself is in mapping_planner.hpp; this header is only the data and its file.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

// One pose X_WB of the robot base in the map frame W (planar: x, y, yaw).
struct PathPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  Pose X_WB() const { return PlanarPose(x_m, y_m, yaw_rad); }
  Eigen::Vector2d p_W() const { return Eigen::Vector2d(x_m, y_m); }
};

enum class SegmentReason {
  kCorridor,         // lane/corridor planner: start -> goal
  kKeyPointLeg,      // key-point planner: key point i -> i+1 (first round)
  kKeyPointReverse,  // key-point planner: the reversed second round
  kCoverageSweep,    // coverage: one back-and-forth lane inside a cell
  kLaneChange,       // coverage: from the end of one lane to the start of the next
  kCellTransit,      // coverage: from one cell (or the start) to the next cell, OMPL-planned
  kSpin,             // spin in place (poses share x, y; yaw turns a full circle)
};
const char* SegmentReasonName(SegmentReason reason);

// Poses [first_pose, last_pose] (inclusive). Consecutive segments share no poses.
struct PathSegment {
  std::size_t first_pose = 0;
  std::size_t last_pose = 0;
  SegmentReason reason = SegmentReason::kCorridor;
  std::string detail;  // e.g. "cell 3 lane 2", "key point 1 -> 2"
};

struct PathMetrics {
  double length_m = 0.0;            // translation along the poses
  int turns = 0;                    // heading changes > 30 deg (merged within 0.5 m); spins count 1
  double total_rotation_rad = 0.0;  // sum of |yaw change| between poses, spins included
  double coverage_radius_m = 0.0;   // radius used for the coverage figures
  // Free map cells within coverage_radius_m of the path / all free map cells.
  double coverage_fraction = 0.0;
  // Same over the robot's reachable free space (free cells with clearance >= robot radius
  // that are connected to the path's start): what a centre-point path can possibly reach.
  double reachable_coverage_fraction = 0.0;
  std::size_t free_cells = 0;
  std::size_t covered_free_cells = 0;
  // Path length driven within coverage_radius_m of path driven more than 3 coverage radii
  // earlier (re-covering ground), metres.
  double repeated_length_m = 0.0;
  // Smallest distance from a pose to an obstacle (occupied or, if so configured, unknown) cell.
  double min_clearance_m = 0.0;
  double compute_time_ms = 0.0;  // wall time of the planning call (not deterministic)
};

// A key point the planner had to move because it lay inside the inflated obstacles.
struct KeyPointAdjustment {
  std::size_t index = 0;        // in the caller's list
  Eigen::Vector2d requested_W;  // metres
  Eigen::Vector2d used_W;       // nearest safe cell centre, metres
  double deviation_m = 0.0;
};

struct MappingPath {
  std::vector<PathPose> poses;
  std::vector<PathSegment> segments;
  PathMetrics metrics;
  std::vector<KeyPointAdjustment> keypoint_adjustments;
  std::vector<std::string> notes;  // non-fatal findings, e.g. unreachable cells skipped
};

// {"frame":"map","poses":[{"x","y","yaw"}],"segments":[...],"metrics":{...},
//  "keypoint_adjustments":[...],"notes":[...]}, written atomically.
std::string MappingPathToJson(const MappingPath& path);
Status SaveMappingPathJson(const MappingPath& path, const std::string& json_path);

}  // namespace vireloc
