#include "sim/localizer/global_search_2d.hpp"

#include <cmath>

#include "vireloc/units.hpp"

namespace vireloc::sim {

Result<GlobalSearch2D> GlobalSearch2D::Create(const GridMap& map,
                                              const GridLocalizerOptions2D& options) {
  const double width_m = map.width_cells() * map.resolution_m();
  const double height_m = map.height_cells() * map.resolution_m();
  // The map's centre in W (the grid frame G may be turned by origin_yaw).
  const Pose X_WG = PlanarPose(map.origin_x_m(), map.origin_y_m(), map.origin_yaw_rad());
  const Pose X_W_centre = X_WG * PlanarPose(0.5 * width_m, 0.5 * height_m, 0.0);
  GridLocalizerOptions2D global = options;
  global.search.linear_window_m = 0.5 * std::hypot(width_m, height_m);
  global.search.angular_window_rad = kPi;
  global.search.translation_delta_cost_weight = 0.0;
  global.search.rotation_delta_cost_weight = 0.0;
  auto localizer = GridLocalizer2D::Create(map, global);
  if (!localizer.ok()) return Status::Error("global search: " + localizer.message());
  return GlobalSearch2D(std::move(*localizer), X_W_centre);
}

Result<PrimaryLocalization> GlobalSearch2D::Localize(const LidarPoints& scan) const {
  auto found = localizer_->Localize({X_W_centre_}, scan);
  if (found.ok() && found->found) found->guess_index = -1;  // no guess was given
  return found;
}

std::string GlobalSearch2D::Description() const {
  return "whole grid, every heading (branch and bound)";
}

}  // namespace vireloc::sim
