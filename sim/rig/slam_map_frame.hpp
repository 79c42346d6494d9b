// Where a true pose lies in the SLAM's map frame M. The map (LiDAR grid or cloud,
// keyframes, objects) is built at the SLAM's estimates, so it is a slightly warped copy
// of the world; a relocalization result is right when it matches the robot's true pose
// *as the map would place it*, not its pose in W. This carries a true pose through
// the local SLAM error of the nearest mapping poses (an inverse-distance blend of their
// drift errors, jitter excluded): at a mapping pose it gives that pose's drifted
// estimate exactly; away from the path the nearest stretch of the path decides. With
// no drift it is the identity. Evaluation and the sensors' side use it; the SDK never.
#pragma once

#include <vector>

#include "sim/rig/slam_drift.hpp"

namespace vireloc::sim {

class SlamMapFrame {
 public:
  SlamMapFrame() = default;  // the identity (no mapping poses)
  // `states` and `drift.errors` side by side (same length; extra entries ignored).
  SlamMapFrame(const std::vector<RobotState>& states, const SlamDriftTrajectory& drift);

  // The local error at p_W.
  PlanarError ErrorAt(const Eigen::Vector2d& p_W) const;
  Pose ToMap(const Pose& X_WB) const;
  Eigen::Vector3d ToMap(const Eigen::Vector3d& p_W) const;

 private:
  std::vector<Eigen::Vector2d> positions_W_;
  std::vector<PlanarError> errors_;
};

}  // namespace vireloc::sim
