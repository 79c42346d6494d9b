#include "sim/world/generator/lamp_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::sim {
namespace {

// The fixture panel is 0.6 m square; 0.1 m more keeps it off a wall's face.
constexpr double kLampClearance_m = 0.8;

bool LampFits(const LayoutCanvas& canvas, const Eigen::Vector2d& p_m, double z_m) {
  OrientedBox box;
  box.center_m = p_m;
  box.size_m = Eigen::Vector3d(kLampClearance_m, kLampClearance_m, 0.2);
  box.z_min_m = z_m - 0.1;
  return !canvas.Blocked(box);
}

}  // namespace

int AddLampGrid(LayoutCanvas& canvas, const LampGridOptions& options) {
  const Eigen::Vector2d half = canvas.half_size_m();
  // An even count across x, so the west and east groups are the same size.
  const int columns = std::max(2, 2 * static_cast<int>(std::lround(half.x() / options.spacing_m)));
  const int rows = std::max(1, static_cast<int>(std::lround(2.0 * half.y() / options.spacing_m)));
  const double z_m = canvas.ceiling_m() - options.below_ceiling_m;
  int added = 0;
  for (int column = 0; column < columns; ++column) {
    for (int row = 0; row < rows; ++row) {
      const Eigen::Vector2d cell(-half.x() + (column + 0.5) * 2.0 * half.x() / columns,
                                 -half.y() + (row + 0.5) * 2.0 * half.y() / rows);
      for (const double shift_m : {0.0, 0.5, -0.5, 1.0, -1.0}) {
        const Eigen::Vector2d p(RoundToMillimetre(cell.x() + shift_m), RoundToMillimetre(cell.y()));
        if (!LampFits(canvas, p, z_m)) continue;
        LampSpec lamp;
        lamp.name = canvas.UniqueName("lamp");
        lamp.position_m = Eigen::Vector3d(p.x(), p.y(), RoundToMillimetre(z_m));
        lamp.intensity = options.intensity;
        lamp.range_m = options.range_m;
        lamp.color_rgb = options.color_rgb;
        lamp.group = column < columns / 2 ? "west" : "east";
        canvas.scene().lamps.push_back(lamp);
        ++added;
        break;
      }
    }
  }
  return added;
}

}  // namespace vireloc::sim
