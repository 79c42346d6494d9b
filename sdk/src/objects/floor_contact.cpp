#include "objects/floor_contact.hpp"

#include <cmath>

namespace vireloc::internal {

std::optional<FloorContact> FloorContactOf(const ObjectObservation& view, double border_margin_px,
                                           double edge_px) {
  if (!std::isfinite(view.floor_z_m) || !UsableEdges(view, border_margin_px).use[3]) return std::nullopt;
  const CameraIntrinsics& k = view.intrinsics;
  const Eigen::Vector3d ray_W = view.X_WC.linear() * PixelRayC(k, view.box.center_x_px(), view.box.y_max_px);
  const Eigen::Vector3d eye_W = view.X_WC.translation();
  const double eye_height_m = eye_W.z() - view.floor_z_m;
  if (ray_W.z() > -1e-3 || eye_height_m <= 0) return std::nullopt;  // must look down at the floor
  FloorContact contact;
  contact.foot_W = eye_W + (-eye_height_m / ray_W.z()) * ray_W;
  // Ground range r below height h is seen at atan(h / r) under the horizon; an angle
  // error d moves it by (r^2 + h^2) / h * d.
  const double range_m = (contact.foot_W - eye_W).head<2>().norm();
  contact.tolerance_m = (range_m * range_m + eye_height_m * eye_height_m) / eye_height_m * (edge_px / k.fy_px);
  return contact;
}

}  // namespace vireloc::internal
