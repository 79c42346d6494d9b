// Boustrophedon cellular decomposition of the robot's free space, and the back-and-forth
// sweep lanes inside each cell.
//
// The decomposition runs on a coarse grid (blocks of fine cells; a block is free only if
// all its fine cells are safe) so a 2000 x 2000 cell map decomposes in milliseconds;
// lanes are then placed and stretched on the fine grid, column by column, so they reach
// the inflated obstacle boundary exactly. A sweep line moves along u; each maximal run of
// free blocks in one coarse column is an interval; an interval continues a cell while the
// overlap with the previous column is one-to-one, otherwise (split or merge: a critical
// event) cells close and new ones open. Ordering the cells and connecting them is left to
// the coverage planner.
#pragma once

#include <vector>

#include "planning/inflation_layer.hpp"

namespace vireloc::internal {

// The fine safe cells of one free component, seen with u along the sweep direction.
// transposed = false: u = column, v = row (vertical lanes in the grid frame);
// transposed = true:  u = row, v = column (horizontal lanes).
class SweepGrid {
 public:
  SweepGrid(const InflationLayer& layer, int component, bool transposed)
      : layer_(layer), component_(component), transposed_(transposed) {}
  int u_size() const { return transposed_ ? layer_.height() : layer_.width(); }
  int v_size() const { return transposed_ ? layer_.width() : layer_.height(); }
  GridCell ToCell(int u, int v) const { return transposed_ ? GridCell{v, u} : GridCell{u, v}; }
  bool Safe(int u, int v) const {
    if (u < 0 || v < 0 || u >= u_size() || v >= v_size()) return false;
    const GridCell cell = ToCell(u, v);
    return layer_.IsSafe(cell) && layer_.Component(cell) == component_;
  }
  // All fine cells (u, v0..v1) are safe.
  bool ColumnSafe(int u, int v0, int v1) const;
  bool transposed() const { return transposed_; }

 private:
  const InflationLayer& layer_;
  int component_;
  bool transposed_;
};

// One sweep lane: fine column u from v_begin to v_end (inclusive, v_begin <= v_end).
struct Lane {
  int u = 0;
  int v_begin = 0;
  int v_end = 0;
};

struct CoverageCell {
  std::vector<Lane> lanes;  // in increasing u
};

// block_cells: fine cells per coarse block side; spacing_cells: lane spacing in fine cells.
std::vector<CoverageCell> DecomposeBoustrophedon(const SweepGrid& grid, int block_cells,
                                                 double spacing_cells);

}  // namespace vireloc::internal
