// One detection of an object tied to the camera pose it was seen from: the input of
// triangulation and ellipsoid refinement.
#pragma once

#include <limits>

#include "objects/conic_projection.hpp"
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
  // Box edges a nearer detection of the same frame may have drawn (occluded_edges.hpp):
  // false ones are not the object's outline. All true when unknown.
  EdgeMask unoccluded;
};

// The box edges that are the object's own outline: neither cut by the image border
// nor drawn by a nearer object.
inline EdgeMask UsableEdges(const ObjectObservation& v, double border_margin_px) {
  return Both(UncutEdges(v.box, v.intrinsics.width_px, v.intrinsics.height_px, border_margin_px),
              v.unoccluded);
}

}  // namespace vireloc::internal
