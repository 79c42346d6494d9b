#include "sim/world/free_space.hpp"

#include <cmath>
#include <limits>

#include "sim/world/floor_plan_mesh.hpp"

namespace vireloc::sim {
namespace {

// The disc's rim is sampled this densely when checking it stays on the floor; a
// floor edge can cut in by at most r * (1 - cos(pi / n)) between samples (2% of r).
constexpr int kRimSamples = 16;

}  // namespace

FreeSpace::FreeSpace(std::vector<std::vector<Eigen::Vector2d>> floor_polygons_m,
                     std::vector<OrientedBox> obstacles)
    : floors_m_(std::move(floor_polygons_m)) {
  for (OrientedBox& box : obstacles) {
    if (box.z_max_m() > kMinObstacleTop_m && box.z_min_m < kMaxObstacleBottom_m) {
      obstacles_.push_back(box);
    }
  }
  bounds_.min_m = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  bounds_.max_m = -bounds_.min_m;
  for (const auto& polygon : floors_m_) {
    for (const Eigen::Vector2d& p : polygon) {
      bounds_.min_m = bounds_.min_m.cwiseMin(p);
      bounds_.max_m = bounds_.max_m.cwiseMax(p);
    }
  }
  if (floors_m_.empty()) bounds_ = Bounds2d{};
}

bool FreeSpace::OnFloor(const Eigen::Vector2d& p_m) const {
  for (const auto& polygon : floors_m_) {
    if (PolygonContains(polygon, p_m)) return true;
  }
  return false;
}

bool FreeSpace::IsFree(double x_m, double y_m, double radius_m) const {
  const Eigen::Vector2d p(x_m, y_m);
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !(radius_m >= 0.0)) return false;
  if (!OnFloor(p)) return false;
  if (radius_m > 0.0) {
    for (int i = 0; i < kRimSamples; ++i) {
      const double angle = 2.0 * M_PI * i / kRimSamples;
      if (!OnFloor(p + radius_m * Eigen::Vector2d(std::cos(angle), std::sin(angle)))) return false;
    }
  }
  for (const OrientedBox& box : obstacles_) {
    if (box.FootprintDistance(p) <= radius_m) return false;
  }
  return true;
}

}  // namespace vireloc::sim
