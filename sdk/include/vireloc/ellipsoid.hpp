// Ellipsoids: how the SDK models an object in 3D (after OA-SLAM). Nine numbers: the
// centre, the orientation of the object frame O and three semi-axes along O's axes.
// Its image in a pinhole camera is an ellipse, computed in closed form from the dual
// quadric Q* = X_WO diag(a^2, b^2, c^2, -1) X_WO^T as the dual conic C* = P Q* P^T.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vireloc/detection.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

struct Ellipsoid {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();   // metres, world frame
  Eigen::Matrix3d R_WO = Eigen::Matrix3d::Identity();   // columns: O's axes in W
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Ones();  // along O's x, y, z

  // X_WO: the object frame in the world.
  Pose X_WO() const;
  // Q* in world coordinates (4x4, symmetric).
  Eigen::Matrix4d DualQuadric_W() const;
  // True when the world point lies inside (or on) the ellipsoid.
  bool Contains(const Eigen::Vector3d& p_W) const;
};

// The image of `ellipsoid` seen by a camera at X_WC with `intrinsics` (undistorted).
struct ProjectedEllipse {
  Eigen::Matrix3d dual_conic;   // C*, normalised so that C*(2,2) = -1
  BoxPx box;                    // tight box of the ellipse, not clipped to the image
  Eigen::Vector2d center_px;    // centre of the ellipse (not the image of the 3D centre)
};

// Fails (with the reason) when the camera is inside the ellipsoid or the ellipsoid
// crosses or lies behind the camera's principal plane: its image is then no ellipse.
Result<ProjectedEllipse> ProjectEllipsoid(const Ellipsoid& ellipsoid,
                                          const CameraIntrinsics& intrinsics,
                                          const Pose& X_WC);

}  // namespace vireloc
