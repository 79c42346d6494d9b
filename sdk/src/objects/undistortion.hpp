// Detection boxes in ideal pinhole pixels. A detector draws its box around the object
// in the camera's distorted image; the object pipelines project ellipsoids with the
// pinhole model (fx, fy, cx, cy), so the box is undistorted first: the midpoints of
// its four edges are undistorted (OpenCV's model of the camera, cv::undistortPoints or
// cv::fisheye::undistortPoints) and give the new edges. Which edges the image border
// cut is decided on the box as detected, where the border is straight.
#pragma once

#include <vector>

#include "common/pixel_undistortion.hpp"
#include "objects/conic_projection.hpp"
#include "vireloc/detection.hpp"
#include "vireloc/image.hpp"

namespace vireloc::internal {

// The undistorted box (same fx, fy, cx, cy); the box itself without distortion.
// An invalid box stays as it is.
BoxPx UndistortBox(const BoxPx& box, const CameraIntrinsics& intrinsics);

// In place: every box undistorted. `border_uncut` (may be null) gets, per detection,
// the edges the image border did not cut, judged on the box as detected.
void UndistortDetections(const CameraIntrinsics& intrinsics, double border_margin_px,
                         std::vector<Detection>* detections, std::vector<EdgeMask>* border_uncut);

}  // namespace vireloc::internal
