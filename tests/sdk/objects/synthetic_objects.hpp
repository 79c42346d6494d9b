// Shared synthetic scenes for the object tests: a pinhole camera, look-at poses, a
// forward robot camera mount, the pixel of a point and noise-free boxes of projected
// ellipsoids.
#pragma once

#include <random>

#include "vireloc/ellipsoid.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"

namespace vireloc::test {

inline CameraIntrinsics TestIntrinsics() {
  CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx_px = 500;
  k.fy_px = 500;
  k.cx_px = 319.5;
  k.cy_px = 239.5;
  return k;
}

// A camera at `eye_W` looking at `target_W`, image y pointing down (world z up).
inline Pose LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d z = (target_W - eye_W).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Pose X_WC = Pose::Identity();
  X_WC.linear().col(0) = x;
  X_WC.linear().col(1) = y;
  X_WC.linear().col(2) = z;
  X_WC.translation() = eye_W;
  return X_WC;
}

// A robot camera mounted at t_BC looking along the base's x axis, level (OpenCV axes:
// image x to the base's right, image y down).
inline Pose ForwardMount(const Eigen::Vector3d& t_BC) {
  Pose X_BC = Pose::Identity();
  X_BC.linear().col(0) = -Eigen::Vector3d::UnitY();
  X_BC.linear().col(1) = -Eigen::Vector3d::UnitZ();
  X_BC.linear().col(2) = Eigen::Vector3d::UnitX();
  X_BC.translation() = t_BC;
  return X_BC;
}

// Where the camera at X_WC (no distortion) sees the point p_W.
inline Eigen::Vector2d PixelOf(const CameraIntrinsics& k, const Pose& X_WC,
                               const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  return {k.fx_px * p_C.x() / p_C.z() + k.cx_px, k.fy_px * p_C.y() / p_C.z() + k.cy_px};
}

inline Ellipsoid MakeEllipsoid(const Eigen::Vector3d& c, const Eigen::Vector3d& axes,
                               double yaw_rad, double tilt_rad = 0.0) {
  Ellipsoid e;
  e.center_W = c;
  e.semi_axes_m = axes;
  e.R_WO = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()))
               .toRotationMatrix();
  return e;
}

inline BoxPx Jitter(BoxPx b, double sigma_px, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, sigma_px);
  b.x_min_px += n(rng);
  b.y_min_px += n(rng);
  b.x_max_px += n(rng);
  b.y_max_px += n(rng);
  return b;
}

}  // namespace vireloc::test
