// Where a round robot can stand: inside the walkable floor area and clear of walls,
// pillars, buildings and object footprints. Built from the scene description (not
// from the meshes), so it is exact for boxes and conservative for furniture (the
// object's bounding rectangle).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/world/oriented_box.hpp"

namespace vireloc::sim {

struct Bounds2d {
  Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
  bool Contains(const Eigen::Vector2d& p_m) const {
    return (p_m.array() >= min_m.array()).all() && (p_m.array() <= max_m.array()).all();
  }
};

class FreeSpace {
 public:
  // Boxes reaching above the floor (z_max > 0.02 m) and starting below the robot
  // (z_min < 1.8 m) block; lintels over doorways and ceiling lamps do not.
  static constexpr double kMinObstacleTop_m = 0.02;
  static constexpr double kMaxObstacleBottom_m = 1.8;

  FreeSpace() = default;
  FreeSpace(std::vector<std::vector<Eigen::Vector2d>> floor_polygons_m,
            std::vector<OrientedBox> obstacles);

  // True when the disc of radius_m around (x_m, y_m) lies on the floor and touches
  // no obstacle. radius_m = 0 tests the point.
  bool IsFree(double x_m, double y_m, double radius_m) const;
  bool OnFloor(const Eigen::Vector2d& p_m) const;
  // The box around every floor polygon.
  const Bounds2d& bounds() const { return bounds_; }

 private:
  std::vector<std::vector<Eigen::Vector2d>> floors_m_;
  std::vector<OrientedBox> obstacles_;
  Bounds2d bounds_;
};

}  // namespace vireloc::sim
