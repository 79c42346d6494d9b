#include "renderers/osmesa/camera_matrices.hpp"

#include <cmath>

namespace vireloc::render {

Eigen::Matrix4d ClipFromCamera(const PinholeModel& pinhole) {
  const double w = pinhole.width_px, h = pinhole.height_px;
  const double n = pinhole.near_m, f = pinhole.far_m;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  // x_ndc * z = (2 fx / W) x + (2 (cx + 0.5) / W - 1) z, and likewise for y.
  m(0, 0) = 2.0 * pinhole.fx_px / w;
  m(0, 2) = 2.0 * (pinhole.cx_px + 0.5) / w - 1.0;
  m(1, 1) = 2.0 * pinhole.fy_px / h;
  m(1, 2) = 2.0 * (pinhole.cy_px + 0.5) / h - 1.0;
  m(2, 2) = (f + n) / (f - n);
  m(2, 3) = -2.0 * f * n / (f - n);
  m(3, 2) = 1.0;
  return m;
}

Eigen::Matrix4d ClipFromWorld(const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC) {
  return ClipFromCamera(pinhole) * X_WC.inverse().matrix();
}

Eigen::Matrix4d SunClipFromWorld(const Eigen::Vector3d& travel_direction_W,
                                 const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W) {
  // Light frame S: z along the light's travel, x/y any orthonormal completion.
  const Eigen::Vector3d z_S = travel_direction_W.normalized();
  const Eigen::Vector3d helper =
      std::abs(z_S.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x_S = helper.cross(z_S).normalized();
  const Eigen::Vector3d y_S = z_S.cross(x_S);
  Eigen::Matrix3d R_SW;
  R_SW.row(0) = x_S.transpose();
  R_SW.row(1) = y_S.transpose();
  R_SW.row(2) = z_S.transpose();

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p_W((corner & 1) ? max_W.x() : min_W.x(),
                              (corner & 2) ? max_W.y() : min_W.y(),
                              (corner & 4) ? max_W.z() : min_W.z());
    const Eigen::Vector3d p_S = R_SW * p_W;
    lo = lo.cwiseMin(p_S);
    hi = hi.cwiseMax(p_S);
  }
  // A margin so surfaces on the box faces stay strictly inside the depth range.
  const Eigen::Vector3d margin = 0.01 * (hi - lo) + Eigen::Vector3d::Constant(0.05);
  lo -= margin;
  hi += margin;

  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = R_SW;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    ortho(i, i) = 2.0 / (hi[i] - lo[i]);
    ortho(i, 3) = -(hi[i] + lo[i]) / (hi[i] - lo[i]);
  }
  return ortho * view;
}

Eigen::Matrix4d TextureFromClip() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() *= 0.5;
  m.topRightCorner<3, 1>().setConstant(0.5);
  return m;
}

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace vireloc::render
