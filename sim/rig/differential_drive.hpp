// A differential-drive robot that follows a list of planar waypoints and yields its
// ground-truth pose X_WB at a fixed frame rate. Motion is deliberately simple and
// exact: at each waypoint it turns in place (at the maximum angular speed) to face
// the next one, then drives straight at the linear speed; a waypoint that gives a
// yaw is also turned to on arrival. No collision checking: paths come from the
// planner, which already avoided obstacles. Noise on the pose the SDK sees is
// primary_slam_pose.hpp's job.
#pragma once

#include <optional>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct Waypoint {
  double x_m = 0.0;  // in the world W, on the floor
  double y_m = 0.0;
  std::optional<double> yaw_rad;  // heading to hold on arrival; none = keep driving direction
};

struct DifferentialDriveOptions {
  double linear_speed_mps = 0.5;
  double max_angular_speed_radps = 1.5707963267948966;  // 90 deg/s
  double frame_rate_hz = 10.0;
  int max_frames = 1'000'000;  // refuses paths that would take longer (a units mistake)
};

// The robot at one frame: frame k is at time k / frame_rate_hz exactly.
struct RobotState {
  int frame_index = 0;
  double time_s = 0.0;
  Pose X_WB = Pose::Identity();   // ground truth, base on the floor (z = 0)
  double linear_speed_mps = 0.0;  // commanded at this instant
  double angular_speed_radps = 0.0;
};

// Waypoints from full planar poses X_WB (their yaws become arrival headings).
std::vector<Waypoint> WaypointsFromPoses(const std::vector<Pose>& X_WB);

// Ok when valid; otherwise an error "<field> = <value>: <rule>".
Status ValidateDifferentialDriveOptions(const DifferentialDriveOptions& options);

// Drives from the first waypoint (starting with its yaw, or facing the second one)
// through every other in order, and samples the motion at the frame rate from t = 0
// until the first frame at or after the end, so the last state is the final pose.
// Fails on invalid options, an empty path, a non-finite coordinate, or a path
// longer than max_frames.
Result<std::vector<RobotState>> FollowPath(const std::vector<Waypoint>& path,
                                           const DifferentialDriveOptions& options);

}  // namespace vireloc::sim
