#include "renderers/osmesa/view_frustum.hpp"

namespace vireloc::render {
namespace {

// Slack on every plane: boxes touching the volume within this distance are kept, so
// float rounding in the box bounds or in GL's clipper never drops a visible pixel.
constexpr double kMarginM = 0.01;

Eigen::Vector4f PlaneInWorld(const Eigen::Vector3d& n_C, double offset_m,
                             const Eigen::Isometry3d& X_WC) {
  // Plane in C: n_C . p_C + offset >= 0. With p_C = R_CW (p_W - t_W):
  // (R_WC n_C) . p_W + offset - (R_WC n_C) . t_W >= 0.
  const Eigen::Vector3d n_W = X_WC.linear() * n_C.normalized();
  const double d = offset_m / n_C.norm() - n_W.dot(X_WC.translation()) + kMarginM;
  return Eigen::Vector4f(static_cast<float>(n_W.x()), static_cast<float>(n_W.y()),
                         static_cast<float>(n_W.z()), static_cast<float>(d));
}

}  // namespace

constexpr int kNearPlane = 4;  // index in planes_W_

ViewFrustum::ViewFrustum(const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC) {
  const double left = (-0.5 - pinhole.cx_px) / pinhole.fx_px;  // x/z on the left edge
  const double right = (pinhole.width_px - 0.5 - pinhole.cx_px) / pinhole.fx_px;
  const double top = (-0.5 - pinhole.cy_px) / pinhole.fy_px;
  const double bottom = (pinhole.height_px - 0.5 - pinhole.cy_px) / pinhole.fy_px;
  planes_W_ = {PlaneInWorld({1.0, 0.0, -left}, 0.0, X_WC),
               PlaneInWorld({-1.0, 0.0, right}, 0.0, X_WC),
               PlaneInWorld({0.0, 1.0, -top}, 0.0, X_WC),
               PlaneInWorld({0.0, -1.0, bottom}, 0.0, X_WC),
               PlaneInWorld({0.0, 0.0, 1.0}, -pinhole.near_m, X_WC),  // kNearPlane
               PlaneInWorld({0.0, 0.0, -1.0}, pinhole.far_m, X_WC)};
}

bool ViewFrustum::MayIntersectBox(const Eigen::Vector3f& min_W,
                                  const Eigen::Vector3f& max_W) const {
  for (const Eigen::Vector4f& plane : planes_W_) {
    // The box corner farthest along the inward normal: if even it is outside, all are.
    const Eigen::Vector3f corner((plane.x() >= 0.0f) ? max_W.x() : min_W.x(),
                                 (plane.y() >= 0.0f) ? max_W.y() : min_W.y(),
                                 (plane.z() >= 0.0f) ? max_W.z() : min_W.z());
    if (plane.head<3>().dot(corner) + plane.w() < 0.0f) return false;
  }
  return true;
}

bool ViewFrustum::BoxBeyondNearPlane(const Eigen::Vector3f& min_W,
                                     const Eigen::Vector3f& max_W) const {
  const Eigen::Vector4f& plane = planes_W_[kNearPlane];
  // The corner nearest the camera along the plane normal; the plane's offset holds
  // the margin once in the keeping direction, so it is taken off twice here.
  const Eigen::Vector3f corner((plane.x() >= 0.0f) ? min_W.x() : max_W.x(),
                               (plane.y() >= 0.0f) ? min_W.y() : max_W.y(),
                               (plane.z() >= 0.0f) ? min_W.z() : max_W.z());
  return plane.head<3>().dot(corner) + plane.w() > static_cast<float>(2.0 * kMarginM);
}

}  // namespace vireloc::render
