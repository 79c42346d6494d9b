#include "sim/rig/slam_map_frame.hpp"

#include <algorithm>
#include <utility>

namespace vireloc::sim {
namespace {

// Enough neighbours to smooth over one pass's per-step steps, few enough that a
// distant stretch of the path does not mix in.
constexpr std::size_t kNeighbours = 8;

}  // namespace

SlamMapFrame::SlamMapFrame(const std::vector<RobotState>& states,
                           const SlamDriftTrajectory& drift) {
  const std::size_t n = std::min(states.size(), drift.errors.size());
  for (std::size_t i = 0; i < n; ++i) {
    positions_W_.push_back(states[i].X_WB.translation().head<2>());
    errors_.push_back(drift.errors[i]);
  }
}

PlanarError SlamMapFrame::ErrorAt(const Eigen::Vector2d& p_W) const {
  if (errors_.empty()) return {};
  std::vector<std::pair<double, std::size_t>> by_distance;
  by_distance.reserve(positions_W_.size());
  for (std::size_t i = 0; i < positions_W_.size(); ++i)
    by_distance.push_back({(positions_W_[i] - p_W).squaredNorm(), i});
  const std::size_t k = std::min(kNeighbours, by_distance.size());
  std::partial_sort(by_distance.begin(), by_distance.begin() + k, by_distance.end());
  if (by_distance.front().first == 0.0) return errors_[by_distance.front().second];
  // Blend each neighbour's displacement *at p_W* (not its parameters about W's origin).
  double yaw_rad = 0.0, weights = 0.0;
  Eigen::Vector2d displacement_m = Eigen::Vector2d::Zero();
  for (std::size_t j = 0; j < k; ++j) {
    const double w = 1.0 / by_distance[j].first;
    const PlanarError& error = errors_[by_distance[j].second];
    yaw_rad += w * error.yaw_rad;
    displacement_m += w * (error.Apply(p_W) - p_W);
    weights += w;
  }
  yaw_rad /= weights;
  displacement_m /= weights;
  // The blended error: turn by yaw about p_W, then move p_W by the displacement.
  PlanarError blended;
  blended.yaw_rad = yaw_rad;
  blended.t_m = p_W + displacement_m - Eigen::Rotation2Dd(yaw_rad) * p_W;
  return blended;
}

Pose SlamMapFrame::ToMap(const Pose& X_WB) const {
  return ErrorAt(X_WB.translation().head<2>()).Apply(X_WB);
}

Eigen::Vector3d SlamMapFrame::ToMap(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector2d p_M = ErrorAt(p_W.head<2>()).Apply(Eigen::Vector2d(p_W.head<2>()));
  return {p_M.x(), p_M.y(), p_W.z()};
}

}  // namespace vireloc::sim
