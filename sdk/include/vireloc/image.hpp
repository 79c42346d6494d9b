// Image and camera types the robot hands to the SDK. They are plain views and
// structs so a robot needs neither OpenCV nor any other library to call the API.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "vireloc/frames.hpp"

namespace vireloc {

enum class PixelFormat { kGray8, kRgb8, kBgr8 };

// A non-owning view of an image in memory. Rows are `stride_bytes` apart, the first
// row is the top of the image. The caller keeps the pixels alive during the call.
struct ImageView {
  int width_px = 0;
  int height_px = 0;
  std::size_t stride_bytes = 0;
  PixelFormat format = PixelFormat::kGray8;
  const std::uint8_t* data = nullptr;

  bool empty() const { return data == nullptr || width_px <= 0 || height_px <= 0; }
};

// Lens distortion models of ROS camera_info (`distortion_model`), each with OpenCV's
// coefficient order in CameraIntrinsics::distortion:
//   kPlumbBob            k1 k2 p1 p2 k3           (radial-tangential, OpenCV's default)
//   kRationalPolynomial  k1 k2 p1 p2 k3 k4 k5 k6  (OpenCV's rational model)
//   kEquidistant         k1 k2 k3 k4              (fisheye, cv::fisheye)
// Unused trailing coefficients are 0; all zero is an ideal pinhole.
enum class DistortionModel { kPlumbBob, kRationalPolynomial, kEquidistant };

// "plumb_bob", "rational_polynomial", "equidistant" (the ROS names).
const char* ToString(DistortionModel model);
// The model a ROS name stands for; false (and `model` untouched) for any other name.
bool DistortionModelFromString(const std::string& name, DistortionModel* model);
// The coefficients the model takes: 5, 8 and 4, in the order above.
int DistortionCoefficientCount(DistortionModel model);

// Pinhole intrinsics (ROS camera_info layout) and the lens distortion. Images are
// handed over as the camera delivers them (distorted); the SDK undistorts the pixel
// positions it uses geometrically (detection boxes) with this model.
struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  DistortionModel distortion_model = DistortionModel::kPlumbBob;
  std::array<double, 8> distortion{0, 0, 0, 0, 0, 0, 0, 0};
};

// One camera of the robot's rig: an id the robot chooses (kept in keyframes),
// its intrinsics and its mounting X_BC.
struct CameraInfo {
  int camera_id = 0;
  std::string name;
  CameraIntrinsics intrinsics;
  Pose X_BC = Pose::Identity();
};

}  // namespace vireloc
