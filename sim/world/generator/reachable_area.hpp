// Whether a round robot can reach all of a scene's free space from one start: the free
// cells of a grid (where the robot's disc fits), flooded from the start cell. What a
// coverage planner can visit is the start's part; a free pocket it cannot reach is a
// place a kidnap could drop the robot that was never mapped.
//
// Two ways to say which cells are free: from boxes (the generator's own walls and
// objects, rasterized, fast for many boxes) or from any predicate (a World's IsFree).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "sim/world/free_space.hpp"
#include "sim/world/oriented_box.hpp"

namespace vireloc::sim {

struct FreeCells {
  Bounds2d bounds;
  double cell_m = 0.1;
  int columns = 0;
  int rows = 0;
  std::vector<std::uint8_t> free;  // row-major, 1 = the disc fits at the cell centre

  Eigen::Vector2d Center(int column, int row) const;
};

// FreeSpace's rule (on the floor polygon, clear of boxes that reach above the floor and
// start below the robot's height) for a disc of radius_m, at every cell centre.
FreeCells RasterizeFreeCells(const std::vector<Eigen::Vector2d>& floor_polygon_m,
                             const std::vector<OrientedBox>& obstacles, double radius_m,
                             double cell_m);
FreeCells SampleFreeCells(const Bounds2d& bounds, double cell_m,
                          const std::function<bool(const Eigen::Vector2d&)>& is_free);

// One connected set of free cells the start cannot reach.
struct FreePocket {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();  // mean of its cells
  double area_m2 = 0.0;
};

struct ReachReport {
  bool start_free = false;
  double free_m2 = 0.0;             // every free cell
  double reachable_m2 = 0.0;        // the start's 4-connected part
  std::vector<FreePocket> pockets;  // the rest, largest first

  double reachable_share() const { return free_m2 > 0.0 ? reachable_m2 / free_m2 : 0.0; }
};

ReachReport MeasureReach(const FreeCells& cells, const Eigen::Vector2d& start_m);

}  // namespace vireloc::sim
