// The dominant wall direction of a building, from its occupancy grid. Most indoor
// spaces are "Manhattan": walls meet at right angles and the furniture stands along
// them. The object mapper can use the direction as a prior on the yaw of objects
// whose boxes leave it open (ObjectMapperOptions::wall_yaw_rad): an object seen only
// from one straight stretch of path has a family of footprints, turned and resized,
// that all project to the same boxes.
#pragma once

#include "vireloc/grid_map.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

struct WallDirection {
  // In W, in [-pi/4, pi/4): walls run along this yaw and along yaw + 90 deg.
  double yaw_rad = 0.0;
  // In [0, 1]: how consistently the outline of the occupied space follows the two
  // directions (1: every wall; a round room or scattered clutter: near 0).
  double strength = 0.0;
};

// From the gradients of the occupancy along the outline of the occupied cells (unknown
// cells count as not occupied), each direction weighted by the gradient's strength,
// modulo 90 deg. Errors on an invalid grid (or a non-finite origin yaw) or one with no
// occupied cell next to a free or unknown one. A pure function: safe from any thread.
Result<WallDirection> DominantWallDirection(const GridMap& grid);

}  // namespace vireloc
