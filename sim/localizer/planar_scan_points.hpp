// A LiDAR scan as the 2D matcher sees it: returns moved into the base frame B,
// flattened onto its floor plane, and thinned by a voxel grid so dense near-range
// returns do not outvote the few far ones that pin the pose down.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vireloc/primary_localizer.hpp"

namespace vireloc::sim {

// Keeps finite returns within max_range_m of the LiDAR; one point per
// voxel_size_m square (the first in scan order, so the result is deterministic);
// voxel_size_m <= 0 keeps all.
std::vector<Eigen::Vector2d> PlanarPointsInBase(const LidarPoints& scan, double max_range_m,
                                                double voxel_size_m);

}  // namespace vireloc::sim
