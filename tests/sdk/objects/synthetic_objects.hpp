// Shared synthetic scenes for the object tests: a pinhole camera, look-at poses, a
// forward robot camera mount, the pixel of a point, noise-free boxes of projected
// ellipsoids, and a ten-object room.
#pragma once

#include <random>

#include "vireloc/ellipsoid.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/object_map.hpp"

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

// The robot's forward camera: TestIntrinsics, 1 m up, 0.1 m ahead of the base.
inline CameraInfo RobotCamera() {
  CameraInfo c;
  c.camera_id = 3;
  c.intrinsics = TestIntrinsics();
  c.X_BC = ForwardMount({0.1, 0.0, 1.0});
  return c;
}

// 10 objects in a 10 x 8 m room, 4 labels, duplicates of each.
inline ObjectMap TenObjectMap() {
  struct Spec {
    const char* label;
    double x, y, z, a, b, c, yaw;
  };
  const Spec specs[] = {
      {"chair", 6.0, 1.0, 0.45, 0.3, 0.3, 0.45, 0.3},
      {"chair", 7.0, -1.5, 0.45, 0.3, 0.3, 0.45, 1.2},
      {"chair", 3.0, 3.5, 0.45, 0.3, 0.3, 0.45, 2.0},
      {"table", 5.0, -0.2, 0.4, 0.8, 0.5, 0.4, 0.1},
      {"table", 8.5, 2.5, 0.4, 0.7, 0.45, 0.4, 1.4},
      {"plant", 6.5, 3.0, 0.6, 0.25, 0.25, 0.6, 0.0},
      {"plant", 9.0, -2.8, 0.6, 0.25, 0.25, 0.6, 0.0},
      {"plant", 4.0, -3.0, 0.6, 0.3, 0.3, 0.5, 0.0},
      {"monitor", 5.2, -0.1, 1.05, 0.05, 0.3, 0.2, 0.1},
      {"monitor", 8.0, 0.8, 1.2, 0.05, 0.35, 0.25, -0.3},
  };
  ObjectMap map;
  int id = 100;
  for (const Spec& s : specs) {
    MapObject o;
    o.id = id++;
    o.label = s.label;
    o.ellipsoid = MakeEllipsoid({s.x, s.y, s.z}, {s.a, s.b, s.c}, s.yaw);
    o.observation_count = 30;
    map.Add(o);  // valid by construction (the relocalizer tests check Add itself)
  }
  return map;
}

}  // namespace vireloc::test
