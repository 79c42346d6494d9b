// Frames and transforms used across the vireloc API (monogram notation).
//
// Frame letters:
//   W  world: the LiDAR-SLAM map frame, z up.
//   B  robot base: x forward, y left, z up, on the floor below the robot's centre.
//   L  a LiDAR: x forward, y left, z up.
//   C  a camera: OpenCV convention, x right, y down, z along the optical axis.
//   K  the camera of a stored keyframe.
//   O  an object (ellipsoid) frame: origin at its centre, axes along its semi-axes.
//
// X_AB is the pose of frame B in frame A and maps B coordinates into A:
//   p_AP = X_AB * p_BP, and X_AC = X_AB * X_BC (inner letters must match).
// Foreign conventions are translated once at the boundary (ORB-SLAM's Tcw is X_CW).
#pragma once

#include <Eigen/Geometry>

namespace vireloc {

using Pose = Eigen::Isometry3d;

// A planar robot pose X_WB from (x, y, yaw): the base on the floor plane z = 0.
inline Pose PlanarPose(double x_m, double y_m, double yaw_rad) {
  Pose X_WB = Pose::Identity();
  X_WB.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  X_WB.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WB;
}

// The heading (rotation about W's z axis) of a pose, in radians in (-pi, pi].
inline double YawOf(const Pose& X_WB) {
  const Eigen::Vector3d x_axis = X_WB.linear().col(0);
  return std::atan2(x_axis.y(), x_axis.x());
}

// Rotation angle between two poses, in radians in [0, pi].
inline double AngleBetween(const Pose& X_A, const Pose& X_B) {
  return Eigen::AngleAxisd(X_A.linear().transpose() * X_B.linear()).angle();
}

}  // namespace vireloc
