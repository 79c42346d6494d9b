// MappingPlanner's hidden state: the map it owns and the inflation layer built on it.
#pragma once

#include "planning/inflation_layer.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc {

struct MappingPlanner::Impl {
  Impl(GridMap grid, const MappingPlannerOptions& planner_options)
      : map(std::move(grid)),
        options(planner_options),
        layer(map, internal::InflationOptions{planner_options.robot_radius_m,
                                              planner_options.inflation_decay_m,
                                              planner_options.unknown_is_obstacle}) {}
  GridMap map;  // declared before layer: the layer refers to it
  MappingPlannerOptions options;
  internal::InflationLayer layer;
};

}  // namespace vireloc
