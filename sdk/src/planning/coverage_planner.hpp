// Complete coverage path planning (CCPP): boustrophedon cells swept back and forth, the
// cells visited greedily by geodesic distance (nearest unvisited cell entry next, so cells
// are not revisited), and every lane change and cell-to-cell transit planned
// collision-free with OMPL on the fine inflated grid.
#pragma once

#include "planning/inflation_layer.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc::internal {

Result<MappingPath> PlanCoveragePath(const InflationLayer& layer, const CoverageOptions& coverage,
                                     const MappingPlannerOptions& options);

}  // namespace vireloc::internal
