// P3P through OpenCV (AP3P): camera poses from three world points and their pixels.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"

namespace vireloc::internal {

// Up to four camera poses X_WC under which the three points p_W project to the three
// pixels (undistorted, `intrinsics`). Solutions with a point behind the camera or
// non-finite numbers are dropped; an empty result means no solution.
std::vector<Pose> SolveP3P(const std::array<Eigen::Vector3d, 3>& points_W,
                           const std::array<Eigen::Vector2d, 3>& pixels,
                           const CameraIntrinsics& intrinsics);

}  // namespace vireloc::internal
