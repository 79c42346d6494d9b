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

// Pinhole intrinsics (ROS camera_info layout). Distortion follows OpenCV's
// plumb_bob / rational_polynomial coefficient order; empty means none.
struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};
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
