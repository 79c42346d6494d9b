// The primary LiDAR SLAM's drift while mapping. A real SLAM's estimate wanders off the
// truth as the robot travels (scan matching errs a little at every step, and a heading
// error turns every later step) until a loop closure pulls it back to what the map
// already holds. The LiDAR map is built at these estimates and the SDK is told them,
// so the map the robot relocalizes in carries the SLAM's own distortions.
//
// Model (planar: x, y and yaw about W's vertical; z, roll and pitch are untouched):
//   - every step of length ds adds, in the body frame, a position error of standard
//     deviation drift_m_per_m * sqrt(ds / 1 m) per axis and a heading error of
//     drift_deg_per_m * sqrt(ds / 1 m): a random walk whose spread after one metre is
//     the configured value and grows with the square root of the distance; the heading
//     error grows the position error further, as in a real SLAM (about 1 % of the
//     distance after 100 m with the defaults).
//   - a constraint to the older map (a "loop closure") forms when the robot comes
//     within loop_closure_radius_m of a pose it passed at least
//     loop_closure_min_travel_m of travel earlier (at most once per
//     loop_closure_spacing_m of travel): the estimate snaps to the earlier pose's
//     error plus a small residual, and the correction is spread linearly over the
//     travel since the previous closure, as a pose-graph optimisation distributes it.
//     Drift therefore grows on new ground and stays bounded where the robot works
//     within sight of what it mapped.
// Every random number is drawn from (scenario seed, frame index) in its own stream.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/rig/differential_drive.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct SlamDriftOptions {
  double drift_m_per_m = 0.01;   // position error std per axis after 1 m of travel
  double drift_deg_per_m = 0.1;  // heading error std after 1 m of travel
  // A LiDAR SLAM keeps matching each scan against the older parts of its map within
  // reach: Cartographer builds constraints to every finished submap within 15 m
  // (max_constraint_distance), LIO-SAM searches 15 m for loop candidates
  // (historyKeyframeSearchRadius). So the error is pulled back to the map's wherever
  // the robot passes within 15 m of what it mapped at least a submap's travel (10 m)
  // earlier; only new ground lets it drift. Without this, scans from places with
  // different heading errors would smear every wall they all see, as no SLAM map does.
  double loop_closure_radius_m = 15.0;  // 0: no loop closures
  double loop_closure_min_travel_m = 10.0;
  double loop_closure_spacing_m = 2.0;
  // What scan-to-map matching leaves: a few cm and, over a 360 deg scan of walls tens
  // of metres away, a few hundredths of a degree.
  double loop_closure_residual_m = 0.03;    // std per axis
  double loop_closure_residual_deg = 0.05;  // std of the heading
};

// Ok when valid; otherwise "<field> = <value>: <rule>" (all finite and >= 0).
Status ValidateSlamDrift(const SlamDriftOptions& options);

// A planar rigid error E of the map frame M relative to the world W: a point p_W lies
// at R(yaw) * p_W + t in M.
struct PlanarError {
  double yaw_rad = 0.0;
  Eigen::Vector2d t_m = Eigen::Vector2d::Zero();

  Eigen::Vector2d Apply(const Eigen::Vector2d& p_W) const;
  // X_WB's pose in M: translation through E, heading turned by yaw (z, roll, pitch kept).
  Pose Apply(const Pose& X_WB) const;
};

struct SlamDriftTrajectory {
  std::vector<PlanarError> errors;  // per state: the SLAM's error at that pose (no jitter)
  std::vector<int> loop_closures;   // state indices where a loop closed
};

// One error per state, in order. The first state's error is zero: the map frame is
// anchored where mapping starts.
SlamDriftTrajectory SimulateSlamDrift(const std::vector<RobotState>& states,
                                      const SlamDriftOptions& options, std::uint64_t scenario_seed);

}  // namespace vireloc::sim
