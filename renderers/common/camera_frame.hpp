// What a camera backend returns for one exposure, and the pinhole model it draws
// with. Kept beside SceneGeometry so the simulator's detector and rig can use
// camera output without depending on the GL backend.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace vireloc::render {

// Pinhole projection, OpenCV camera frame C (x right, y down, z forward):
// u = fx * x / z + cx, v = fy * y / z + cy, with pixel (0, 0) the centre of the
// top-left pixel. Rendered images are undistorted.
struct PinholeModel {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 525.0, fy_px = 525.0;
  double cx_px = 319.5, cy_px = 239.5;
  double near_m = 0.05, far_m = 200.0;
};

// One rendered frame. Row 0 is the top of the image; all buffers are width*height.
struct CameraFrame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;            // RGB8, 3 bytes per pixel, after exposure/gain/noise
  std::vector<std::uint32_t> instance_ids;  // exact id of the mesh drawn there, kNoInstance = sky
  std::vector<float> depth_m;               // metric z-depth along the optical axis; 0 = nothing hit
};

}  // namespace vireloc::render
