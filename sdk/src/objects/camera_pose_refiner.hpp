// Refines a camera pose X_WC so the projected boxes of known ellipsoids fit their
// detections (the same closed-form box-bounds residual as the ellipsoid refiner,
// differentiated by the camera instead). Fitting the projected ellipse rather than the
// image of the ellipsoid's centre removes the bias P3P on box centres carries: the
// centre of a projected ellipsoid is not the projection of its centre.
#pragma once

#include <vector>

#include "objects/conic_projection.hpp"
#include "vireloc/detection.hpp"
#include "vireloc/ellipsoid.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

struct PoseRefineMatch {
  const Ellipsoid* ellipsoid = nullptr;  // in W; outlives the call
  BoxPx box;                             // its detection
  EdgeMask unoccluded;                   // edges no nearer detection may have drawn
};

struct PoseRefineOptions {
  double border_margin_px = 2.0;
  double huber_px = 4.0;
  int max_iterations = 20;
};

// Fails with fewer than 3 usable matches or when Ceres finds no usable solution.
Result<Pose> RefineCameraPose(const Pose& X_WC, const CameraIntrinsics& intrinsics,
                              const std::vector<PoseRefineMatch>& matches,
                              const PoseRefineOptions& options);

// A ground robot's base pose X_WB (on the floor z = 0, upright) refined over x, y and
// yaw only, the camera at X_BC: three unknowns, so two matches can already fix it.
// Fails with fewer than 2 usable matches or when Ceres finds no usable solution.
Result<Pose> RefinePlanarBasePose(const Pose& X_WB, const Pose& X_BC,
                                  const CameraIntrinsics& intrinsics,
                                  const std::vector<PoseRefineMatch>& matches,
                                  const PoseRefineOptions& options);

}  // namespace vireloc::internal
