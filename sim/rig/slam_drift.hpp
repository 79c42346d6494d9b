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
//   - a loop closes when the robot comes within loop_closure_radius_m of a pose it
//     passed at least loop_closure_min_travel_m of travel earlier (at most once per
//     loop_closure_spacing_m of travel): the estimate snaps to the earlier pose's
//     error plus a small residual, and the correction is spread linearly over the
//     travel since the previous closure, as a pose-graph optimisation distributes it.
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
  // LiDAR loop closure finds the place again where scans overlap: LIO-SAM searches
  // 15 m around (historyKeyframeSearchRadius), Cartographer builds constraints up to
  // 15 m (max_constraint_distance); scan matching of a 2D scan succeeds reliably
  // closer, so 5 m. A loop needs real travel in between, never the last stretch of a
  // straight drive: 25 m, 5 times the radius.
  double loop_closure_radius_m = 5.0;  // 0: no loop closures
  double loop_closure_min_travel_m = 25.0;
  double loop_closure_spacing_m = 2.0;
  double loop_closure_residual_m = 0.03;   // std per axis of the error left after a closure
  double loop_closure_residual_deg = 0.2;  // ... and of the heading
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
