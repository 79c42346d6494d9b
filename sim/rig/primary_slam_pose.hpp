// The per-frame jitter of the pose the robot's own LiDAR SLAM reports while mapping:
// seeded Gaussian error in x, y and yaw on top of its drifted estimate (slam_drift.hpp).
// This, never the ground truth, is what the harness hands the SDK. Each frame's
// jitter is drawn from (scenario seed, frame index) alone (sensor_seeds.hpp), so it
// does not depend on which frames were computed before.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/rig/differential_drive.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct PrimarySlamNoise {
  double position_sigma_m = 0.02;  // per axis, x and y of W
  double yaw_sigma_deg = 0.5;
};

// Ok when valid; otherwise "<field> = <value>: <rule>" (sigmas finite and >= 0).
Status ValidatePrimarySlamNoise(const PrimarySlamNoise& noise);

// X_WB with the frame's error applied (z, roll and pitch untouched).
Pose NoisySlamPose(const Pose& X_WB, const PrimarySlamNoise& noise, std::uint64_t scenario_seed,
                   std::uint64_t frame_index);

// One noisy pose per state, in order (uses each state's frame_index).
std::vector<Pose> PrimarySlamPoses(const std::vector<RobotState>& states,
                                   const PrimarySlamNoise& noise, std::uint64_t scenario_seed);

}  // namespace vireloc::sim
