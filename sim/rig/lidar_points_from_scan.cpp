#include "sim/rig/lidar_points_from_scan.hpp"

namespace vireloc::sim {

LidarPoints ToLidarPoints(const render::LidarScan& scan, const Pose& X_BL, double timestamp_s) {
  LidarPoints points;
  points.X_BL = X_BL;
  points.timestamp_s = timestamp_s;
  points.points_L.reserve(static_cast<std::size_t>(scan.ReturnCount()));
  for (int i = 0; i < scan.RayCount(); ++i) {
    if (scan.HasReturn(i)) points.points_L.push_back(scan.points_L[i].cast<double>());
  }
  return points;
}

}  // namespace vireloc::sim
