// One camera's intrinsics as read from a YAML file in the ROS camera_info layout
// (what `camera_calibration` writes), and its conversions to the renderer's
// PinholeModel and to the SDK's CameraIntrinsics. Loading is strict: an unknown key,
// a wrong matrix shape or an impossible value is an error naming file and field.
// Mounting (X_BC) is the rig's business (rig_config.hpp), not this file's.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "renderers/common/camera_frame.hpp"
#include "vireloc/image.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct CameraCalibration {
  std::string camera_name;  // `camera_name`; may be empty
  int width_px = 0;         // `image_width`
  int height_px = 0;        // `image_height`
  // From `camera_matrix` (row-major [fx 0 cx; 0 fy cy; 0 0 1]), pixel (0, 0) the
  // centre of the top-left pixel, as in ROS and OpenCV.
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  std::string distortion_model = "plumb_bob";     // the only model accepted
  std::vector<double> distortion{0, 0, 0, 0, 0};  // k1 k2 p1 p2 k3

  bool HasDistortion() const;
};

// Reads and validates `path`. Errors: "<path>: <field> = <value>: <rule>".
Result<CameraCalibration> LoadCameraCalibration(const std::string& path);
// The same from a parsed node (inline intrinsics in a rig file): `file` and
// `field_prefix` (e.g. "cameras[0].camera_info") only label the errors.
Result<CameraCalibration> ParseCameraCalibration(const YAML::Node& node, const std::string& file,
                                                 const std::string& field_prefix);

// The renderer's model; near/far clipping planes in metres are the caller's choice.
render::PinholeModel ToPinholeModel(const CameraCalibration& calibration, double near_m,
                                    double far_m);
// What the SDK is told about the camera.
CameraIntrinsics ToCameraIntrinsics(const CameraCalibration& calibration);

}  // namespace vireloc::sim
