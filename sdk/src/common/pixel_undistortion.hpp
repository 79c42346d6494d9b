// Pixel positions of a distorted camera image mapped through the camera's lens model
// (OpenCV's: cv::undistortPoints, or cv::fisheye::undistortPoints for a fisheye), to
// ideal pinhole pixels (the object pipelines' boxes) or to normalized image coordinates
// (the point pipelines' rays: x = X/Z, y = Y/Z in the camera frame).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "vireloc/image.hpp"
#include "vireloc/orb_features.hpp"

namespace vireloc::internal {

// True when the model is not an ideal pinhole: any non-zero coefficient, or a fisheye.
bool HasDistortion(const CameraIntrinsics& intrinsics);

// The same pixels as an ideal pinhole with the same fx, fy, cx, cy would see them.
std::vector<Eigen::Vector2d> UndistortToPinholePixels(const std::vector<Eigen::Vector2d>& pixels,
                                                      const CameraIntrinsics& intrinsics);

// Normalized image coordinates of the pixels' rays.
std::vector<Eigen::Vector2d> UndistortToNormalized(const std::vector<Eigen::Vector2d>& pixels,
                                                   const CameraIntrinsics& intrinsics);

// The same for ORB keypoints (their x_px, y_px), in their order.
std::vector<Eigen::Vector2d> UndistortToNormalized(const std::vector<Keypoint>& keypoints,
                                                   const CameraIntrinsics& intrinsics);

// Pixels per normalized unit, for thresholds given in pixels: the mean of fx and fy.
inline double FocalPx(const CameraIntrinsics& k) { return 0.5 * (k.fx_px + k.fy_px); }

}  // namespace vireloc::internal
