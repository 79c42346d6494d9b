// The primary SLAM's drift model: spread per metre as configured, loop closures pull the
// estimate back, the map frame carries true poses through the local error.
#include "sim/rig/slam_drift.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "sim/rig/slam_map_frame.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

// A straight drive along +x, one state every `step_m`.
std::vector<RobotState> StraightLine(double length_m, double step_m) {
  std::vector<RobotState> states;
  for (int i = 0; i * step_m <= length_m + 1e-9; ++i) {
    RobotState state;
    state.frame_index = i;
    state.X_WB = PlanarPose(i * step_m, 0.0, 0.0);
    states.push_back(state);
  }
  return states;
}

// Around a 10 m x 6 m rectangle `laps` times (32 m a lap), heading along the edge.
std::vector<RobotState> Rectangle(int laps, double step_m) {
  const Eigen::Vector2d corners[] = {{0, 0}, {10, 0}, {10, 6}, {0, 6}};
  std::vector<RobotState> states;
  for (int lap = 0; lap < laps; ++lap) {
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2d a = corners[c], b = corners[(c + 1) % 4];
      const double length_m = (b - a).norm();
      const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
      for (double s = 0; s < length_m - 1e-9; s += step_m) {
        RobotState state;
        state.frame_index = static_cast<int>(states.size());
        const Eigen::Vector2d p = a + (b - a) * (s / length_m);
        state.X_WB = PlanarPose(p.x(), p.y(), yaw);
        states.push_back(state);
      }
    }
  }
  RobotState last;
  last.frame_index = static_cast<int>(states.size());
  last.X_WB = PlanarPose(0, 0, 0);
  states.push_back(last);
  return states;
}

double PositionError(const PlanarError& error, const RobotState& state) {
  return (error.Apply(state.X_WB).translation() - state.X_WB.translation()).norm();
}

SlamDriftOptions NoLoopClosures(double m_per_m, double deg_per_m) {
  SlamDriftOptions options;
  options.drift_m_per_m = m_per_m;
  options.drift_deg_per_m = deg_per_m;
  options.loop_closure_radius_m = 0.0;
  return options;
}

}  // namespace

TEST_CASE("no drift gives the truth and the identity map frame", "[slam_drift]") {
  const std::vector<RobotState> states = Rectangle(2, 0.25);
  const SlamDriftTrajectory drift = SimulateSlamDrift(states, NoLoopClosures(0, 0), 3);
  REQUIRE(drift.errors.size() == states.size());
  const SlamMapFrame map_frame(states, drift);
  for (std::size_t i = 0; i < states.size(); ++i)
    CHECK(PositionError(drift.errors[i], states[i]) == 0.0);
  const Pose X_WB = PlanarPose(4.2, 2.5, 1.0);
  CHECK(map_frame.ToMap(X_WB).isApprox(X_WB));
}

TEST_CASE("the heading spread after L metres is drift_deg_per_m times sqrt(L)", "[slam_drift]") {
  const std::vector<RobotState> states = StraightLine(49.0, 0.5);
  const SlamDriftOptions options = NoLoopClosures(0.01, 0.2);
  double sum_yaw2 = 0, sum_y2 = 0;
  const int runs = 400;
  for (int seed = 1; seed <= runs; ++seed) {
    const SlamDriftTrajectory drift = SimulateSlamDrift(states, options, seed);
    const PlanarError& end = drift.errors.back();
    sum_yaw2 += end.yaw_rad * end.yaw_rad;
    const Pose X_MB = end.Apply(states.back().X_WB);
    sum_y2 += X_MB.translation().y() * X_MB.translation().y();
  }
  const double yaw_std_deg = RadToDeg(std::sqrt(sum_yaw2 / runs));
  // sqrt(49 m) = 7: 1.4 deg. 400 runs estimate a std to about +-3.5 % (1 sigma).
  CHECK(yaw_std_deg == Approx(0.2 * 7.0).epsilon(0.12));
  // The heading error bends the path: lateral spread ~ sigma_yaw * L^1.5 / sqrt(3)
  // (0.40 m here) plus the direct 0.07 m, far beyond the position-only term.
  const double lateral_std_m = std::sqrt(sum_y2 / runs);
  const double expected_m =
      std::hypot(DegToRad(0.2) * std::pow(49.0, 1.5) / std::sqrt(3.0), 0.01 * 7.0);
  CHECK(lateral_std_m == Approx(expected_m).epsilon(0.15));
}

TEST_CASE("a loop closure pulls the estimate back to the start's", "[slam_drift]") {
  const std::vector<RobotState> states = Rectangle(3, 0.25);
  SlamDriftOptions closing;
  closing.drift_m_per_m = 0.02;
  closing.drift_deg_per_m = 0.5;
  SlamDriftOptions open = closing;
  open.loop_closure_radius_m = 0.0;
  double open_sum_m = 0, closed_sum_m = 0;
  int closures = 0;
  const int runs = 50;
  for (int seed = 1; seed <= runs; ++seed) {
    const SlamDriftTrajectory with = SimulateSlamDrift(states, closing, seed);
    const SlamDriftTrajectory without = SimulateSlamDrift(states, open, seed);
    CHECK(without.loop_closures.empty());
    closures += static_cast<int>(with.loop_closures.size());
    closed_sum_m += PositionError(with.errors.back(), states.back());
    open_sum_m += PositionError(without.errors.back(), states.back());
  }
  // Three laps close a loop at least every lap.
  CHECK(closures >= 2 * runs);
  // Back at the start after 96 m: open, about half a metre off on average (a loop
  // undoes part of its own heading error); closed, within a few residuals of the
  // start's zero error.
  INFO("mean error back at the start: open " << open_sum_m / runs << " m, closed "
                                             << closed_sum_m / runs << " m");
  CHECK(open_sum_m / runs > 0.3);
  CHECK(closed_sum_m / runs < 0.15);
  CHECK(closed_sum_m < 0.25 * open_sum_m);
}

TEST_CASE("the same seed gives the same drift and another seed another", "[slam_drift]") {
  const std::vector<RobotState> states = Rectangle(1, 0.5);
  const SlamDriftOptions options;
  const SlamDriftTrajectory a = SimulateSlamDrift(states, options, 11);
  const SlamDriftTrajectory b = SimulateSlamDrift(states, options, 11);
  const SlamDriftTrajectory c = SimulateSlamDrift(states, options, 12);
  CHECK(a.errors.back().t_m == b.errors.back().t_m);
  CHECK(a.errors.back().yaw_rad == b.errors.back().yaw_rad);
  CHECK(a.errors.back().yaw_rad != c.errors.back().yaw_rad);
}

TEST_CASE("the map frame gives a mapping pose its estimate and blends between poses",
          "[slam_drift]") {
  const std::vector<RobotState> states = StraightLine(20.0, 0.5);
  const SlamDriftTrajectory drift = SimulateSlamDrift(states, NoLoopClosures(0.05, 1.0), 5);
  const SlamMapFrame map_frame(states, drift);
  for (std::size_t i : {std::size_t{0}, std::size_t{17}, states.size() - 1}) {
    const Pose expected = drift.errors[i].Apply(states[i].X_WB);
    CHECK(map_frame.ToMap(states[i].X_WB).isApprox(expected, 1e-12));
  }
  // A pose 2 m beside the path's middle moves with the path there, not with its ends.
  const Pose beside = PlanarPose(10.0, 2.0, 0.3);
  const Pose X_MB = map_frame.ToMap(beside);
  const Pose at_middle = drift.errors[20].Apply(beside);
  const Pose at_end = drift.errors.back().Apply(beside);
  const double to_middle_m = (X_MB.translation() - at_middle.translation()).norm();
  const double to_end_m = (X_MB.translation() - at_end.translation()).norm();
  CHECK(to_middle_m < 0.5 * to_end_m);
  CHECK(map_frame.ToMap(Eigen::Vector3d(10.0, 2.0, 1.5)).z() == 1.5);
}

TEST_CASE("drift options must be finite and not negative", "[slam_drift]") {
  SlamDriftOptions options;
  CHECK(ValidateSlamDrift(options).ok());
  options.drift_deg_per_m = -0.1;
  CHECK(ValidateSlamDrift(options).message() == "drift_deg_per_m = -0.1: must be finite and >= 0");
  options = SlamDriftOptions();
  options.loop_closure_radius_m = NAN;
  CHECK_FALSE(ValidateSlamDrift(options).ok());
}

}  // namespace vireloc::sim
