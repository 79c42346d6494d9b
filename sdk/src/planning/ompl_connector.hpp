// Collision-free connections between two points of the map, planned with OMPL on the
// inflation layer: RRT* with a length + inflation-cost objective for lanes and key-point
// legs, RRT-Connect for coverage transits (after OMPL's straight-motion check), then
// OMPL's shortcutting and B-spline smoothing, every result re-checked on the fine grid.
// Both stop on an iteration count so a seed always gives the same path, and a hopeless
// query ends with an error instead of hanging.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "planning/inflation_layer.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

enum class ConnectionKind { kOptimal, kTransit };

struct ConnectionRequest {
  ConnectionKind kind = ConnectionKind::kOptimal;
  int iterations = 4000;         // planner loop iterations (termination condition)
  std::uint32_t seed = 1;        // OMPL's global seed, set before the query
  double clearance_weight = 2.0; // cost = integral of (1 + weight * inflation cost) ds
  bool smooth = true;            // shortcut + B-spline smoothing
};

// A polyline from a_W to b_W (both included), every segment safe on `layer`.
// Errors: an endpoint unsafe, the points in different free components, no solution
// within the iteration budget.
Result<std::vector<Eigen::Vector2d>> PlanConnection(const InflationLayer& layer,
                                                    const Eigen::Vector2d& a_W,
                                                    const Eigen::Vector2d& b_W,
                                                    const ConnectionRequest& request);

// "(x, y)" with 2 decimals, for messages.
std::string FormatPoint(const Eigen::Vector2d& p_W);

}  // namespace vireloc::internal
