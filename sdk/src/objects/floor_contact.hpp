// Where a box says a standing object touches the floor. For a ground robot the floor
// is the base frame's height (ObjectObservation::floor_z_m), and the ray through the
// midpoint of the box's lower edge meets it at the object's near foot: one box, one
// place in W, without triangulation. The mapper gates association with it: two like
// desks one behind the other down a row fall into one box-IoU track, yet their feet
// lie metres apart.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "objects/object_observation.hpp"

namespace vireloc::internal {

struct FloorContact {
  Eigen::Vector3d foot_W = Eigen::Vector3d::Zero();
  // How far along the floor the foot moves when the lower edge is off by `edge_px`
  // (FloorContactOf): the depth a few pixels carry grows with the square of the range.
  double tolerance_m = 0.0;
};

// Nullopt when the floor height is unknown, the lower edge is cut by the image border
// or drawn by a nearer object (UsableEdges), or the ray through it does not look down
// at the floor.
std::optional<FloorContact> FloorContactOf(const ObjectObservation& view, double border_margin_px,
                                           double edge_px);

}  // namespace vireloc::internal
