// An upright box in W (rotated about z only): the shape walls, pillars, buildings
// and object footprints share, for both the meshes and the free-space query.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace vireloc::sim {

struct OrientedBox {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();  // along the box's x, y, and height
  double z_min_m = 0.0;

  double z_max_m() const { return z_min_m + size_m.z(); }

  // Distance in the xy plane from p to the box footprint (0 inside).
  double FootprintDistance(const Eigen::Vector2d& p_m) const {
    const Eigen::Vector2d d = p_m - center_m;
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const Eigen::Vector2d outside = (local.cwiseAbs() - 0.5 * size_m.head<2>()).cwiseMax(0.0);
    return outside.norm();
  }
};

}  // namespace vireloc::sim
