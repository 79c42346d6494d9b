// Ceiling lamps of a generated scene: a regular grid over the hall, as buildings are
// lit, in switch groups by half (west / east), so lighting studies can turn one off.
// A lamp that would sit in or next to a wall reaching the ceiling moves to the nearest
// free spot along its row or is left out.
#pragma once

#include "sim/world/generator/layout_canvas.hpp"

namespace vireloc::sim {

struct LampGridOptions {
  double spacing_m = 4.0;  // about: the count per side is rounded, lamps centred in cells
  double below_ceiling_m = 0.1;
  double intensity = 3.0;
  double range_m = 7.0;
  Eigen::Vector3f color_rgb{1.0f, 0.95f, 0.85f};
};

// Returns the number of lamps added.
int AddLampGrid(LayoutCanvas& canvas, const LampGridOptions& options);

}  // namespace vireloc::sim
