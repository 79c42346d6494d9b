// The matching view of an occupancy grid: one float probability per cell (how
// likely a LiDAR return lands there) in the grid frame G, plus the pyramid of
// max-grids that bounds match scores for branch-and-bound. Built once per map;
// read-only afterwards, so any number of threads may share it.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vireloc/grid_map.hpp"

namespace vireloc::sim {

class ProbabilityGrid2D {
 public:
  // Occupancy v in 0..100 becomes clamp(v / 100, floor, ceiling); unknown cells
  // (and everything outside the map) get `unknown_probability`, so a scan cannot
  // score by lying in space the map never saw.
  ProbabilityGrid2D(const GridMap& map, float floor_probability, float ceiling_probability,
                    float unknown_probability);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  float outside() const { return outside_; }
  const float* data() const { return probabilities_.data(); }

  float At(int col, int row) const {
    if (col < 0 || row < 0 || col >= width_ || row >= height_) return outside_;
    return probabilities_[static_cast<std::size_t>(row) * width_ + col];
  }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.0;
  float outside_ = 0.0f;
  std::vector<float> probabilities_;  // row-major, row 0 = lowest y
};

// Level h holds, at (col, row), the max probability over the cells
// [col, col + 2^h) x [row, row + 2^h): the best any scan point can score for a
// whole block of 2^h x 2^h integer offsets. Stored as 8-bit (p * 255, rounded up so
// the bound stays a bound) for large maps.
class MaxGridPyramid2D {
 public:
  MaxGridPyramid2D(const ProbabilityGrid2D& grid, int levels);

  int levels() const { return static_cast<int>(levels_.size()); }
  // Upper bound of the probability at (col, row) for offsets of one block at `level`.
  float At(int level, int col, int row) const {
    const Level& l = levels_[level];
    const int c = col + l.pad;
    const int r = row + l.pad;
    if (c < 0 || r < 0 || c >= l.width || r >= l.height) return outside_;
    return l.values[static_cast<std::size_t>(r) * l.width + c] * (1.0f / 255.0f);
  }

 private:
  struct Level {
    int pad = 0;  // 2^h - 1: blocks may start left of / below the map
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> values;
  };
  float outside_ = 0.0f;
  std::vector<Level> levels_;
};

}  // namespace vireloc::sim
