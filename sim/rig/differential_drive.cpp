#include "sim/rig/differential_drive.hpp"

#include <cmath>
#include <sstream>

#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

struct PlanarState {
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

// One piece of motion: a turn in place or a straight drive, starting at `start`.
struct Segment {
  PlanarState start;
  double duration_s = 0.0;
  double linear_speed_mps = 0.0;  // signed speeds; one of the two is zero
  double angular_speed_radps = 0.0;
};

double WrapAngle(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * kPi);  // (-pi, pi]
}

class SegmentBuilder {
 public:
  SegmentBuilder(PlanarState start, const DifferentialDriveOptions& options)
      : state_(start), options_(options) {}

  void TurnTo(double yaw_rad) {
    const double delta_rad = WrapAngle(yaw_rad - state_.yaw_rad);
    if (std::abs(delta_rad) < 1e-12) return;
    const double speed = std::copysign(options_.max_angular_speed_radps, delta_rad);
    segments_.push_back(
        {state_, std::abs(delta_rad) / options_.max_angular_speed_radps, 0.0, speed});
    state_.yaw_rad = WrapAngle(state_.yaw_rad + delta_rad);
  }

  void DriveTo(double x_m, double y_m) {
    const double dx = x_m - state_.x_m, dy = y_m - state_.y_m;
    const double distance_m = std::hypot(dx, dy);
    if (distance_m < 1e-12) return;
    TurnTo(std::atan2(dy, dx));
    segments_.push_back(
        {state_, distance_m / options_.linear_speed_mps, options_.linear_speed_mps, 0.0});
    state_.x_m = x_m;
    state_.y_m = y_m;
  }

  const std::vector<Segment>& segments() const { return segments_; }
  const PlanarState& state() const { return state_; }

 private:
  PlanarState state_;
  const DifferentialDriveOptions& options_;
  std::vector<Segment> segments_;
};

PlanarState InitialState(const std::vector<Waypoint>& path) {
  PlanarState start{path[0].x_m, path[0].y_m, 0.0};
  if (path[0].yaw_rad) {
    start.yaw_rad = WrapAngle(*path[0].yaw_rad);
    return start;
  }
  for (std::size_t i = 1; i < path.size(); ++i) {  // face the first distinct waypoint
    const double dx = path[i].x_m - start.x_m, dy = path[i].y_m - start.y_m;
    if (std::hypot(dx, dy) > 1e-12) {
      start.yaw_rad = std::atan2(dy, dx);
      break;
    }
  }
  return start;
}

// Exact pose `t_s` into a segment (no integration error to accumulate).
PlanarState Advance(const Segment& segment, double t_s) {
  PlanarState state = segment.start;
  state.x_m += segment.linear_speed_mps * t_s * std::cos(state.yaw_rad);
  state.y_m += segment.linear_speed_mps * t_s * std::sin(state.yaw_rad);
  state.yaw_rad = WrapAngle(state.yaw_rad + segment.angular_speed_radps * t_s);
  return state;
}

Status CheckPath(const std::vector<Waypoint>& path) {
  if (path.empty()) return Status::Error("path: empty: needs at least one waypoint");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Waypoint& w = path[i];
    if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m) ||
        (w.yaw_rad && !std::isfinite(*w.yaw_rad))) {
      return Status::Error("path[" + std::to_string(i) + "]: coordinates must be finite");
    }
  }
  return Status::Ok();
}

}  // namespace

std::vector<Waypoint> WaypointsFromPoses(const std::vector<Pose>& X_WB) {
  std::vector<Waypoint> path;
  for (const Pose& pose : X_WB) {
    path.push_back({pose.translation().x(), pose.translation().y(), YawOf(pose)});
  }
  return path;
}

Status ValidateDifferentialDriveOptions(const DifferentialDriveOptions& options) {
  std::ostringstream out;
  if (!(options.linear_speed_mps > 0.0) || !std::isfinite(options.linear_speed_mps)) {
    out << "linear_speed_mps = " << options.linear_speed_mps << ": must be finite and > 0";
  } else if (!(options.max_angular_speed_radps > 0.0) ||
             !std::isfinite(options.max_angular_speed_radps)) {
    out << "max_angular_speed_radps = " << options.max_angular_speed_radps
        << ": must be finite and > 0";
  } else if (!(options.frame_rate_hz > 0.0) || !std::isfinite(options.frame_rate_hz)) {
    out << "frame_rate_hz = " << options.frame_rate_hz << ": must be finite and > 0";
  } else if (options.max_frames < 1) {
    out << "max_frames = " << options.max_frames << ": must be >= 1";
  }
  return out.str().empty() ? Status::Ok() : Status::Error(out.str());
}

Result<std::vector<RobotState>> FollowPath(const std::vector<Waypoint>& path,
                                           const DifferentialDriveOptions& options) {
  if (Status status = ValidateDifferentialDriveOptions(options); !status.ok()) return status;
  if (Status status = CheckPath(path); !status.ok()) return status;

  SegmentBuilder builder(InitialState(path), options);
  for (std::size_t i = 1; i < path.size(); ++i) {
    builder.DriveTo(path[i].x_m, path[i].y_m);
    if (path[i].yaw_rad) builder.TurnTo(*path[i].yaw_rad);
  }
  const std::vector<Segment>& segments = builder.segments();
  double total_s = 0.0;
  for (const Segment& segment : segments) total_s += segment.duration_s;
  const double frame_count = std::ceil(total_s * options.frame_rate_hz - 1e-9) + 1.0;
  if (frame_count > options.max_frames) {
    return Status::Error("path: takes " + std::to_string(total_s) +
                         " s = " + std::to_string(static_cast<long long>(frame_count)) +
                         " frames: more than max_frames = " + std::to_string(options.max_frames));
  }

  std::vector<RobotState> states;
  std::size_t segment_index = 0;
  double segment_start_s = 0.0;
  for (int k = 0; k < static_cast<int>(frame_count); ++k) {
    const double t_s = k / options.frame_rate_hz;
    while (segment_index < segments.size() &&
           t_s >= segment_start_s + segments[segment_index].duration_s) {
      segment_start_s += segments[segment_index].duration_s;
      ++segment_index;
    }
    RobotState state;
    state.frame_index = k;
    state.time_s = t_s;
    PlanarState planar = builder.state();  // past the end: resting at the final pose
    if (segment_index < segments.size()) {
      const Segment& segment = segments[segment_index];
      planar = Advance(segment, t_s - segment_start_s);
      state.linear_speed_mps = segment.linear_speed_mps;
      state.angular_speed_radps = segment.angular_speed_radps;
    }
    state.X_WB = PlanarPose(planar.x_m, planar.y_m, planar.yaw_rad);
    states.push_back(state);
  }
  return states;
}

}  // namespace vireloc::sim
