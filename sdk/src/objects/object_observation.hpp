// One detection of an object tied to the camera pose it was seen from: the input of
// triangulation and ellipsoid refinement.
#pragma once

#include "vireloc/detection.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"

namespace vireloc::internal {

struct ObjectObservation {
  Pose X_WC = Pose::Identity();  // camera in the world (from the primary SLAM and X_BC)
  CameraIntrinsics intrinsics;   // pinhole, undistorted pixels
  BoxPx box;                     // the detection
};

}  // namespace vireloc::internal
