#include "sim/localizer/planar_scan_points.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace vireloc::sim {

std::vector<Eigen::Vector2d> PlanarPointsInBase(const LidarPoints& scan, double max_range_m,
                                                double voxel_size_m) {
  std::vector<Eigen::Vector2d> points_B;
  std::unordered_set<std::uint64_t> occupied_voxels;
  for (const Eigen::Vector3d& p_L : scan.points_L) {
    if (!p_L.allFinite() || p_L.norm() > max_range_m) continue;
    const Eigen::Vector2d p_B = (scan.X_BL * p_L).head<2>();
    if (voxel_size_m > 0.0) {
      const auto ix = static_cast<std::int64_t>(std::floor(p_B.x() / voxel_size_m));
      const auto iy = static_cast<std::int64_t>(std::floor(p_B.y() / voxel_size_m));
      const std::uint64_t key = (static_cast<std::uint64_t>(ix) << 32) ^
                                (static_cast<std::uint64_t>(iy) & 0xFFFFFFFFull);
      if (!occupied_voxels.insert(key).second) continue;
    }
    points_B.push_back(p_B);
  }
  return points_B;
}

}  // namespace vireloc::sim
