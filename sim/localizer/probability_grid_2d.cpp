#include "sim/localizer/probability_grid_2d.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::sim {
namespace {

std::uint8_t QuantizeUp(float p) {
  return static_cast<std::uint8_t>(std::clamp(std::ceil(p * 255.0f), 0.0f, 255.0f));
}

}  // namespace

ProbabilityGrid2D::ProbabilityGrid2D(const GridMap& map, float floor_probability,
                                     float ceiling_probability, float unknown_probability)
    : width_(map.width_cells()),
      height_(map.height_cells()),
      resolution_m_(map.resolution_m()),
      outside_(unknown_probability) {
  probabilities_.resize(map.values().size());
  for (std::size_t i = 0; i < probabilities_.size(); ++i) {
    const int v = map.values()[i];
    probabilities_[i] = (v < 0 || v > 100)
                            ? unknown_probability
                            : std::clamp(v / 100.0f, floor_probability, ceiling_probability);
  }
}

MaxGridPyramid2D::MaxGridPyramid2D(const ProbabilityGrid2D& grid, int levels)
    : outside_(QuantizeUp(grid.outside()) / 255.0f) {
  const std::uint8_t outside_q = QuantizeUp(grid.outside());
  Level base;
  base.width = grid.width();
  base.height = grid.height();
  base.values.resize(static_cast<std::size_t>(base.width) * base.height);
  for (int row = 0; row < base.height; ++row) {
    for (int col = 0; col < base.width; ++col) {
      base.values[static_cast<std::size_t>(row) * base.width + col] =
          QuantizeUp(grid.At(col, row));
    }
  }
  levels_.push_back(std::move(base));
  // Level h from level h-1: a 2s-block is the union of four s-blocks.
  for (int h = 1; h < levels; ++h) {
    const Level& prev = levels_.back();
    const int s = 1 << (h - 1);
    Level next;
    next.pad = (1 << h) - 1;
    next.width = grid.width() + next.pad;
    next.height = grid.height() + next.pad;
    next.values.resize(static_cast<std::size_t>(next.width) * next.height);
    auto prev_at = [&](int col, int row) {  // col, row in map cells
      const int c = col + prev.pad;
      const int r = row + prev.pad;
      if (c < 0 || r < 0 || c >= prev.width || r >= prev.height) return outside_q;
      return prev.values[static_cast<std::size_t>(r) * prev.width + c];
    };
    for (int r = 0; r < next.height; ++r) {
      for (int c = 0; c < next.width; ++c) {
        const int col = c - next.pad;
        const int row = r - next.pad;
        next.values[static_cast<std::size_t>(r) * next.width + c] =
            std::max({prev_at(col, row), prev_at(col + s, row), prev_at(col, row + s),
                      prev_at(col + s, row + s)});
      }
    }
    levels_.push_back(std::move(next));
  }
}

}  // namespace vireloc::sim
