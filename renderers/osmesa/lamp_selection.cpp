#include "renderers/osmesa/lamp_selection.hpp"

#include <algorithm>
#include <array>

namespace vireloc::render {
namespace {

// Inward unit normals (camera frame C) of the frustum's four side planes, which all
// pass through the optical centre. The image spans u in [-0.5, width - 0.5].
std::array<Eigen::Vector3d, 4> SidePlaneNormals_C(const PinholeModel& pinhole) {
  const double left = (-0.5 - pinhole.cx_px) / pinhole.fx_px;   // x/z on the left edge
  const double right = (pinhole.width_px - 0.5 - pinhole.cx_px) / pinhole.fx_px;
  const double top = (-0.5 - pinhole.cy_px) / pinhole.fy_px;
  const double bottom = (pinhole.height_px - 0.5 - pinhole.cy_px) / pinhole.fy_px;
  return {Eigen::Vector3d(1.0, 0.0, -left).normalized(),
          Eigen::Vector3d(-1.0, 0.0, right).normalized(),
          Eigen::Vector3d(0.0, 1.0, -top).normalized(),
          Eigen::Vector3d(0.0, -1.0, bottom).normalized()};
}

bool SphereTouchesFrustum(const Eigen::Vector3d& p_C, double radius_m,
                          const std::array<Eigen::Vector3d, 4>& normals_C,
                          const PinholeModel& pinhole) {
  if (p_C.z() < pinhole.near_m - radius_m || p_C.z() > pinhole.far_m + radius_m) return false;
  for (const Eigen::Vector3d& n_C : normals_C) {
    if (n_C.dot(p_C) < -radius_m) return false;
  }
  return true;
}

}  // namespace

std::vector<int> SelectVisibleLamps(const std::vector<Lamp>& lamps, const PinholeModel& pinhole,
                                    const Eigen::Isometry3d& X_WC, int max_lamps) {
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  const auto normals_C = SidePlaneNormals_C(pinhole);
  std::vector<int> selected;
  std::vector<double> distance_m(lamps.size(), 0.0);
  for (int i = 0; i < static_cast<int>(lamps.size()); ++i) {
    const Lamp& lamp = lamps[i];
    if (!lamp.on || !(lamp.intensity > 0.0f) || !(lamp.range_m > 0.0f)) continue;
    const Eigen::Vector3d p_C = X_CW * lamp.position_W.cast<double>();
    if (!SphereTouchesFrustum(p_C, lamp.range_m, normals_C, pinhole)) continue;
    distance_m[i] = p_C.norm();
    selected.push_back(i);
  }
  if (static_cast<int>(selected.size()) > max_lamps) {
    std::stable_sort(selected.begin(), selected.end(),
                     [&](int a, int b) { return distance_m[a] < distance_m[b]; });
    selected.resize(max_lamps);
  }
  return selected;
}

}  // namespace vireloc::render
