// The report's top view of a 3D LiDAR map: the point cloud flattened into a coarse
// occupancy raster (cells with points between two heights above the floor are
// occupied, cells with only floor points free), so the report draws it like the 2D
// grid: compact SVG runs instead of a million dots. For drawing only; the localizer
// never sees it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "vireloc/grid_map.hpp"

namespace vireloc::sim {

struct CloudTopViewOptions {
  double cell_size_m = 0.5;
  double min_height_m = 0.3;  // above the floor plane z = 0: kerbs and grass stay out
  double max_height_m = 4.0;  // roofs and tree crowns stay out: walls, trunks, cars remain
};

// Empty map (width 0) for an empty cloud.
GridMap CloudTopView(const std::vector<Eigen::Vector3d>& cloud_W,
                     const CloudTopViewOptions& options = {});

}  // namespace vireloc::sim
