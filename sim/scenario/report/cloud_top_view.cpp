#include "sim/scenario/report/cloud_top_view.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::sim {

GridMap CloudTopView(const std::vector<Eigen::Vector3d>& cloud_W,
                     const CloudTopViewOptions& options) {
  if (cloud_W.empty() || !(options.cell_size_m > 0.0)) return GridMap();
  Eigen::Vector2d low(1e18, 1e18), high(-1e18, -1e18);
  for (const Eigen::Vector3d& p_W : cloud_W) {
    low = low.cwiseMin(p_W.head<2>());
    high = high.cwiseMax(p_W.head<2>());
  }
  const double cell_m = options.cell_size_m;
  const int width = std::max(1, static_cast<int>(std::ceil((high.x() - low.x()) / cell_m)) + 1);
  const int height = std::max(1, static_cast<int>(std::ceil((high.y() - low.y()) / cell_m)) + 1);
  GridMap view(width, height, cell_m, low.x(), low.y(), 0.0, GridMap::kUnknown);
  for (const Eigen::Vector3d& p_W : cloud_W) {
    const auto cell = view.WorldToCell(p_W.head<2>());
    if (!cell) continue;
    const bool obstacle = p_W.z() >= options.min_height_m && p_W.z() <= options.max_height_m;
    if (obstacle) {
      view.set_value(*cell, GridMap::kOccupied);
    } else if (view.value(*cell) == GridMap::kUnknown) {
      view.set_value(*cell, GridMap::kFree);
    }
  }
  return view;
}

}  // namespace vireloc::sim
