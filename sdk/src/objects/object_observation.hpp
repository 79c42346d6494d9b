// One detection of an object tied to the camera pose it was seen from: the input of
// triangulation and ellipsoid refinement.
#pragma once

#include <limits>

#include "vireloc/detection.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"

namespace vireloc::internal {

struct ObjectObservation {
  Pose X_WC = Pose::Identity();  // camera in the world (from the primary SLAM and X_BC)
  CameraIntrinsics intrinsics;   // pinhole, undistorted pixels
  BoxPx box;                     // the detection
  // Height of the floor under the robot in W when it took the view: the base frame's
  // origin, on the floor for a ground robot (ROS base_footprint); NaN if unknown.
  double floor_z_m = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace vireloc::internal
