#include "sim/rig/differential_drive.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "sim/rig/primary_slam_pose.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

double ClosestApproach_m(const std::vector<RobotState>& states, double x_m, double y_m) {
  double best_m = 1e9;
  for (const RobotState& state : states) {
    best_m =
        std::min(best_m, (state.X_WB.translation().head<2>() - Eigen::Vector2d(x_m, y_m)).norm());
  }
  return best_m;
}

}  // namespace

TEST_CASE("the robot drives a square, visiting every waypoint at the frame rate") {
  const std::vector<Waypoint> square = {{0, 0, {}}, {4, 0, {}}, {4, 3, {}}, {0, 3, {}}, {0, 0, {}}};
  DifferentialDriveOptions options;
  options.linear_speed_mps = 0.7;
  options.max_angular_speed_radps = 1.0;
  options.frame_rate_hz = 15.0;
  const auto states = FollowPath(square, options);
  REQUIRE(states.ok());

  // 14 m of driving plus three 90 deg turns.
  const double expected_s = 14.0 / 0.7 + 3 * (0.5 * kPi) / 1.0;
  CHECK(states->back().time_s >= expected_s - 1e-9);
  CHECK(states->back().time_s < expected_s + 1.0 / 15.0);

  for (std::size_t k = 0; k < states->size(); ++k) {
    const RobotState& state = (*states)[k];
    CHECK(state.frame_index == static_cast<int>(k));
    CHECK(state.time_s == Approx(k / 15.0).margin(1e-12));
    CHECK(std::abs(state.X_WB.translation().z()) < 1e-12);
    if (k > 0) {
      const RobotState& previous = (*states)[k - 1];
      CHECK(state.time_s > previous.time_s);
      // Never faster than commanded between frames.
      const double step_m = (state.X_WB.translation() - previous.X_WB.translation()).norm();
      CHECK(step_m <= 0.7 / 15.0 + 1e-9);
      CHECK(AngleBetween(state.X_WB, previous.X_WB) <= 1.0 / 15.0 + 1e-9);
    }
  }
  for (const Waypoint& w : square)
    CHECK(ClosestApproach_m(*states, w.x_m, w.y_m) < 0.5 * 0.7 / 15.0 + 1e-9);
  const Eigen::Vector3d end = states->back().X_WB.translation();
  CHECK(end.head<2>().norm() < 1e-9);
  // Last leg drives from (0, 3) to (0, 0): heading -y.
  CHECK(YawOf(states->back().X_WB) == Approx(-0.5 * kPi).margin(1e-9));
  // Driving along the first leg, the robot faces +x.
  CHECK(std::abs(YawOf((*states)[10].X_WB)) < 1e-9);
}

TEST_CASE("waypoint yaws are turned to on arrival, poses convert to waypoints") {
  const std::vector<Pose> poses = {PlanarPose(1, 1, 0.3), PlanarPose(1, 2, kPi)};
  const std::vector<Waypoint> path = WaypointsFromPoses(poses);
  REQUIRE(path.size() == 2);
  CHECK(*path[0].yaw_rad == Approx(0.3));
  DifferentialDriveOptions options;
  const auto states = FollowPath(path, options);
  REQUIRE(states.ok());
  CHECK(YawOf(states->front().X_WB) == Approx(0.3).margin(1e-12));
  CHECK(states->back().X_WB.isApprox(poses[1], 1e-9));
}

TEST_CASE("bad paths and options are errors") {
  DifferentialDriveOptions options;
  CHECK_FALSE(FollowPath({}, options).ok());
  CHECK_FALSE(FollowPath({{0, 0, {}}, {NAN, 1, {}}}, options).ok());
  options.linear_speed_mps = 0.0;
  const auto no_speed = FollowPath({{0, 0, {}}, {1, 0, {}}}, options);
  REQUIRE_FALSE(no_speed.ok());
  CHECK(no_speed.message().find("linear_speed_mps = 0") != std::string::npos);
  options = {};
  options.max_frames = 100;
  const auto too_long = FollowPath({{0, 0, {}}, {1000, 0, {}}}, options);
  REQUIRE_FALSE(too_long.ok());
  CHECK(too_long.message().find("max_frames") != std::string::npos);
}

TEST_CASE("primary SLAM poses: same seed same noise, sigma as configured") {
  const auto states = FollowPath({{0, 0, {}}, {20, 0, {}}}, DifferentialDriveOptions{});
  REQUIRE(states.ok());
  PrimarySlamNoise noise;
  noise.position_sigma_m = 0.05;
  noise.yaw_sigma_deg = 2.0;
  const std::vector<Pose> a = PrimarySlamPoses(*states, noise, 7);
  const std::vector<Pose> b = PrimarySlamPoses(*states, noise, 7);
  const std::vector<Pose> c = PrimarySlamPoses(*states, noise, 8);
  REQUIRE(a.size() == states->size());
  int identical = 0, differs_from_other_seed = 0;
  double sum_sq_x = 0, sum_sq_yaw = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    identical += a[k].matrix() == b[k].matrix();
    differs_from_other_seed += !(a[k].matrix() == c[k].matrix());
    const Pose& truth = (*states)[k].X_WB;
    sum_sq_x += std::pow(a[k].translation().x() - truth.translation().x(), 2);
    sum_sq_yaw += std::pow(std::remainder(YawOf(a[k]) - YawOf(truth), 2 * kPi), 2);
    CHECK(a[k].translation().z() == truth.translation().z());
  }
  CHECK(identical == static_cast<int>(a.size()));
  CHECK(differs_from_other_seed == static_cast<int>(a.size()));
  // ~400 samples: the empirical sigma is within ~10% of the configured one.
  CHECK(std::sqrt(sum_sq_x / a.size()) == Approx(0.05).epsilon(0.15));
  CHECK(std::sqrt(sum_sq_yaw / a.size()) * 180 / kPi == Approx(2.0).epsilon(0.15));

  // A frame's noise does not depend on which other frames were computed.
  CHECK(NoisySlamPose((*states)[5].X_WB, noise, 7, 5).isApprox(a[5], 0.0));
  CHECK(ValidatePrimarySlamNoise({-1.0, 0.0}).message().find("position_sigma_m") == 0);
}

}  // namespace vireloc::sim
