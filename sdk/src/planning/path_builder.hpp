// Turns planned polylines into the public MappingPath: poses at most pose_spacing_m
// apart, each heading along the path, grouped into segments with their reason, and a
// spin in place inserted every spin_every_m metres (for chassis that can turn on the spot).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vireloc/mapping_path.hpp"

namespace vireloc::internal {

class PathBuilder {
 public:
  PathBuilder(double pose_spacing_m, double spin_every_m);

  // Appends a polyline (metres in W). Its first point should be where the previous one
  // ended; it becomes the first pose of the new segment.
  void AppendPolyline(const std::vector<Eigen::Vector2d>& points_W, SegmentReason reason,
                      const std::string& detail);
  bool empty() const { return poses_.empty() && !has_tail_; }
  Eigen::Vector2d last_point() const { return tail_; }
  MappingPath Finish();

 private:
  void OpenSegment(SegmentReason reason, const std::string& detail);
  void CloseSegment();
  void Emit(const Eigen::Vector2d& p_W, double yaw_rad);
  void Spin(const Eigen::Vector2d& p_W, double yaw_rad);

  double pose_spacing_m_;
  double spin_every_m_;
  double since_spin_m_ = 0.0;
  std::vector<PathPose> poses_;
  std::vector<PathSegment> segments_;
  PathSegment open_;
  bool segment_open_ = false;
  bool has_tail_ = false;
  Eigen::Vector2d tail_ = Eigen::Vector2d::Zero();
  double tail_yaw_rad_ = 0.0;
};

}  // namespace vireloc::internal
