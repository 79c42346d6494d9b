// The inflation layer of a grid map: for every cell, the distance to the nearest obstacle
// cell (Euclidean distance transform) and a cost that is lethal within the robot radius
// and decays exponentially beyond it. All collision checks of the planners use it, on the
// map's own (fine) cells. Planning on top of it lives elsewhere.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "vireloc/grid_map.hpp"

namespace vireloc::internal {

struct InflationOptions {
  double robot_radius_m = 0.3;
  double decay_m = 0.5;
  bool unknown_is_obstacle = true;
};

class InflationLayer {
 public:
  InflationLayer(const GridMap& map, const InflationOptions& options);

  const GridMap& map() const { return map_; }
  const InflationOptions& options() const { return options_; }
  int width() const { return map_.width_cells(); }
  int height() const { return map_.height_cells(); }

  bool IsObstacle(GridCell cell) const;
  // Lower bound of the distance from any point of this cell to any point of the nearest
  // obstacle cell centre: (centre distance - 1 cell) * resolution; map edges count as
  // obstacles. Metres; the cell must be inside the map.
  double ClearanceM(GridCell cell) const { return clearance_m_[map_.Index(cell)]; }
  bool IsSafe(GridCell cell) const {
    return map_.Contains(cell) && clearance_m_[map_.Index(cell)] >= options_.robot_radius_m;
  }
  bool IsSafe(const Eigen::Vector2d& p_W) const;
  // 1 in the lethal zone, exp(-(d - radius) / decay) beyond it.
  double Cost(const Eigen::Vector2d& p_W) const;
  // Every cell the segment a -> b passes through is safe (exact traversal).
  bool SegmentSafe(const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W) const;

  // Connected component (8-neighbour) of safe cells; -1 for unsafe cells.
  int Component(GridCell cell) const { return component_[map_.Index(cell)]; }
  int Component(const Eigen::Vector2d& p_W) const;
  // The safe cell nearest to p_W within max_distance_m (centre), or nullopt.
  std::optional<GridCell> NearestSafeCell(const Eigen::Vector2d& p_W, double max_distance_m) const;
  // Distance from the point's cell centre to the nearest obstacle cell centre, metres.
  double ObstacleDistanceM(const Eigen::Vector2d& p_W) const;
  // GridMap::WorldToCell with the origin's rotation precomputed (planners call it millions
  // of times per query).
  std::optional<GridCell> CellOf(const Eigen::Vector2d& p_W) const {
    const double dx = p_W.x() - map_.origin_x_m(), dy = p_W.y() - map_.origin_y_m();
    const double gx = (cos_ * dx + sin_ * dy) * inverse_resolution_;
    const double gy = (-sin_ * dx + cos_ * dy) * inverse_resolution_;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < map_.width_cells() && gy < map_.height_cells())) {
      return std::nullopt;  // also catches NaN
    }
    return GridCell{static_cast<int>(gx), static_cast<int>(gy)};
  }

 private:
  const GridMap& map_;
  InflationOptions options_;
  double cos_ = 1.0, sin_ = 0.0, inverse_resolution_ = 1.0;
  std::vector<float> clearance_m_;
  std::vector<float> cost_;
  std::vector<int> component_;
};

}  // namespace vireloc::internal
