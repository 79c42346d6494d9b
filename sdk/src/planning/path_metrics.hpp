// Quality metrics of a mapping path on a grid map (what coverage planners report):
// length, turns and total rotation, coverage of free space within a radius of the path,
// repeated length, minimum clearance. Timing is the caller's.
#pragma once

#include "planning/inflation_layer.hpp"
#include "vireloc/mapping_path.hpp"

namespace vireloc::internal {

PathMetrics ComputePathMetrics(const InflationLayer& layer, const MappingPath& path,
                               double coverage_radius_m);

// Final guard every planner runs before returning: Ok when every pose and every straight
// step between consecutive poses is safe on the fine grid, else an error naming the pose.
Status CheckPathSafe(const InflationLayer& layer, const MappingPath& path);

}  // namespace vireloc::internal
