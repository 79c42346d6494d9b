#include "planning/path_builder.hpp"

#include <cmath>
#include <cstdio>

namespace vireloc::internal {
namespace {
constexpr int kSpinSteps = 8;  // a full turn in 45 degree steps
}

PathBuilder::PathBuilder(double pose_spacing_m, double spin_every_m)
    : pose_spacing_m_(pose_spacing_m > 0 ? pose_spacing_m : 0.25), spin_every_m_(spin_every_m) {}

void PathBuilder::OpenSegment(SegmentReason reason, const std::string& detail) {
  open_ = PathSegment{poses_.size(), poses_.size(), reason, detail};
  segment_open_ = true;
}

void PathBuilder::CloseSegment() {
  if (!segment_open_) return;
  segment_open_ = false;
  if (poses_.size() <= open_.first_pose) return;  // nothing was added
  open_.last_pose = poses_.size() - 1;
  segments_.push_back(open_);
}

void PathBuilder::Emit(const Eigen::Vector2d& p_W, double yaw_rad) {
  if (!poses_.empty()) {
    const PathPose& last = poses_.back();
    const double step_m = (p_W - last.p_W()).norm();
    if (step_m < 1e-9) return;
    since_spin_m_ += step_m;
  }
  poses_.push_back(PathPose{p_W.x(), p_W.y(), yaw_rad});
  if (spin_every_m_ > 0.0 && since_spin_m_ >= spin_every_m_) {
    Spin(p_W, yaw_rad);
    since_spin_m_ = 0.0;
  }
}

void PathBuilder::Spin(const Eigen::Vector2d& p_W, double yaw_rad) {
  const PathSegment resume = open_;
  CloseSegment();
  char detail[64];
  std::snprintf(detail, sizeof(detail), "spin at (%.2f, %.2f)", p_W.x(), p_W.y());
  OpenSegment(SegmentReason::kSpin, detail);
  for (int k = 1; k <= kSpinSteps; ++k) {
    const double yaw = std::remainder(yaw_rad + 2.0 * M_PI * k / kSpinSteps, 2.0 * M_PI);
    poses_.push_back(PathPose{p_W.x(), p_W.y(), yaw});
  }
  CloseSegment();
  OpenSegment(resume.reason, resume.detail);
}

void PathBuilder::AppendPolyline(const std::vector<Eigen::Vector2d>& points_W,
                                 SegmentReason reason, const std::string& detail) {
  // A polyline that does not start where the last one ended: keep the last end pose.
  if (has_tail_ && !points_W.empty() && (points_W.front() - tail_).norm() > 1e-6) {
    Emit(tail_, tail_yaw_rad_);
  }
  CloseSegment();
  OpenSegment(reason, detail);
  for (std::size_t i = 0; i + 1 < points_W.size(); ++i) {
    const Eigen::Vector2d a = points_W[i], b = points_W[i + 1];
    const double length_m = (b - a).norm();
    if (length_m < 1e-9) continue;
    const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int steps = static_cast<int>(std::ceil(length_m / pose_spacing_m_));
    for (int k = 0; k < steps; ++k) Emit(a + (b - a) * (static_cast<double>(k) / steps), yaw);
    tail_ = b;
    tail_yaw_rad_ = yaw;
    has_tail_ = true;
  }
  if (!has_tail_ && !points_W.empty()) {
    tail_ = points_W.back();
    has_tail_ = true;
  }
}

MappingPath PathBuilder::Finish() {
  if (has_tail_) {
    if (!segment_open_) OpenSegment(segments_.empty() ? SegmentReason::kCorridor
                                                      : segments_.back().reason, "");
    spin_every_m_ = 0.0;  // no spin on the final pose itself; the builder is done
    Emit(tail_, tail_yaw_rad_);
    if (poses_.empty()) poses_.push_back(PathPose{tail_.x(), tail_.y(), tail_yaw_rad_});
  }
  CloseSegment();
  MappingPath path;
  path.poses = std::move(poses_);
  path.segments = std::move(segments_);
  return path;
}

}  // namespace vireloc::internal
