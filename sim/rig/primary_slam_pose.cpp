#include "sim/rig/primary_slam_pose.hpp"

#include <cmath>
#include <sstream>

#include "sim/rig/sensor_seeds.hpp"

namespace vireloc::sim {

Status ValidatePrimarySlamNoise(const PrimarySlamNoise& noise) {
  std::ostringstream out;
  if (!(noise.position_sigma_m >= 0.0) || !std::isfinite(noise.position_sigma_m)) {
    out << "position_sigma_m = " << noise.position_sigma_m << ": must be finite and >= 0";
  } else if (!(noise.yaw_sigma_deg >= 0.0) || !std::isfinite(noise.yaw_sigma_deg)) {
    out << "yaw_sigma_deg = " << noise.yaw_sigma_deg << ": must be finite and >= 0";
  }
  return out.str().empty() ? Status::Ok() : Status::Error(out.str());
}

Pose NoisySlamPose(const Pose& X_WB, const PrimarySlamNoise& noise, std::uint64_t scenario_seed,
                   std::uint64_t frame_index) {
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  SeededRandom random(DeriveSeed(scenario_seed, frame_index, kSlamPoseStream));
  const double dx_m = noise.position_sigma_m * random.Normal();
  const double dy_m = noise.position_sigma_m * random.Normal();
  const double dyaw_rad = noise.yaw_sigma_deg * kDegToRad * random.Normal();
  Pose X_WB_slam = X_WB;
  X_WB_slam.translation() += Eigen::Vector3d(dx_m, dy_m, 0.0);
  // Yaw error about W's vertical through the base, as a planar SLAM would make it.
  X_WB_slam.linear() =
      Eigen::AngleAxisd(dyaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_WB.linear();
  return X_WB_slam;
}

std::vector<Pose> PrimarySlamPoses(const std::vector<RobotState>& states,
                                   const PrimarySlamNoise& noise, std::uint64_t scenario_seed) {
  std::vector<Pose> poses;
  poses.reserve(states.size());
  for (const RobotState& state : states) {
    poses.push_back(NoisySlamPose(state.X_WB, noise, scenario_seed,
                                  static_cast<std::uint64_t>(state.frame_index)));
  }
  return poses;
}

}  // namespace vireloc::sim
