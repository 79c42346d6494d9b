/// @file
/// Reading what a robot records, for tools and examples that start from files: a
/// camera's calibration in the ROS camera_info YAML layout (what ROS's
/// camera_calibration writes) and an image file. Robots that get images and camera
/// info from their drivers do not need this header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/image.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

/// Reads a ROS camera_info YAML file (image_width, image_height, camera_name,
/// camera_matrix, distortion_model, distortion_coefficients; the rectification and
/// projection matrices are ignored). distortion_model is plumb_bob (5 coefficients),
/// rational_polynomial (8) or equidistant (4, fisheye); the images stay as the camera
/// delivers them and the SDK undistorts what it uses geometrically. The camera gets
/// `camera_id` and X_BC = identity (its mounting is the robot's business). Errors name
/// the file and the field.
Result<CameraInfo> LoadCameraInfoFile(const std::string& path, int camera_id = 0);

/// An image that owns its pixels.
struct Image {
  int width_px = 0;
  int height_px = 0;
  PixelFormat format = PixelFormat::kGray8;
  std::vector<std::uint8_t> pixels;  ///< rows packed, top row first

  /// A view of the pixels, valid while this image lives and is not changed.
  ImageView view() const;
};

/// Reads a PNG or JPEG file as 8-bit grey (what the SDK's ORB uses). Errors name the
/// file: missing, not an image, empty, or a JPEG that does not end with its end-of-image
/// marker (a truncated copy; trailing zero bytes after the marker are allowed).
Result<Image> LoadGrayImageFile(const std::string& path);

}  // namespace vireloc
