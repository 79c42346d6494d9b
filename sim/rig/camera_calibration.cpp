#include "sim/rig/camera_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "sim/common/strict_yaml.hpp"

namespace vireloc::sim {
namespace {

// Big enough for any real camera, small enough that a typo (64000) is caught
// before it allocates gigabytes of framebuffer.
constexpr int kMaxImageSidePx = 8192;

// A ROS matrix block {rows, cols, data}; checks the shape and returns data.
std::vector<double> ReadMatrix(StrictYaml& parent, const std::string& key, int rows, int cols) {
  StrictYaml matrix = parent.Child(key);
  matrix.AllowOnly({"rows", "cols", "data"});
  const int actual_rows = matrix.Integer("rows");
  if (actual_rows != rows) matrix.Fail("rows", "must be " + std::to_string(rows));
  const int actual_cols = matrix.Integer("cols");
  if (actual_cols != cols) matrix.Fail("cols", "must be " + std::to_string(cols));
  std::vector<double> data = matrix.Numbers("data", rows * cols);
  matrix.Finish();
  return data;
}

void ReadImageSize(StrictYaml& root, CameraCalibration& calibration) {
  calibration.width_px = root.Integer("image_width");
  if (calibration.width_px < 1 || calibration.width_px > kMaxImageSidePx) {
    root.Fail("image_width", "must be in [1, " + std::to_string(kMaxImageSidePx) + "]");
  }
  calibration.height_px = root.Integer("image_height");
  if (calibration.height_px < 1 || calibration.height_px > kMaxImageSidePx) {
    root.Fail("image_height", "must be in [1, " + std::to_string(kMaxImageSidePx) + "]");
  }
}

void ReadCameraMatrix(StrictYaml& root, CameraCalibration& calibration) {
  const std::vector<double> K = ReadMatrix(root, "camera_matrix", 3, 3);
  const std::string field = "camera_matrix.data";
  auto fail = [&](const std::string& rule) {
    throw YamlError(root.file() + ": " + root.KeyPath(field) + " = " +
                    DescribeYaml(root.Node("camera_matrix")["data"]) + ": " + rule);
  };
  if (!(K[0] > 0.0) || !(K[4] > 0.0)) fail("fx (entry 0) and fy (entry 4) must be > 0");
  // The renderer draws a skew-free pinhole; a non-zero skew could not be honoured.
  if (K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0) {
    fail("must be [fx, 0, cx, 0, fy, cy, 0, 0, 1] (no skew)");
  }
  if (K[2] < 0.0 || K[2] > calibration.width_px) fail("cx (entry 2) must be in [0, image_width]");
  if (K[5] < 0.0 || K[5] > calibration.height_px) fail("cy (entry 5) must be in [0, image_height]");
  calibration.fx_px = K[0];
  calibration.cx_px = K[2];
  calibration.fy_px = K[4];
  calibration.cy_px = K[5];
}

void ReadDistortion(StrictYaml& root, CameraCalibration& calibration) {
  calibration.distortion_model = root.Text("distortion_model");
  if (calibration.distortion_model != "plumb_bob") {
    root.Fail("distortion_model", "must be plumb_bob (the only model the SDK and renderer use)");
  }
  calibration.distortion = ReadMatrix(root, "distortion_coefficients", 1, 5);
}

// ROS files also carry the rectification and projection matrices; a monocular
// camera's are redundant, so they are checked for shape and otherwise ignored.
void SkipOptionalRosMatrices(StrictYaml& root) {
  if (root.Has("rectification_matrix")) ReadMatrix(root, "rectification_matrix", 3, 3);
  if (root.Has("projection_matrix")) ReadMatrix(root, "projection_matrix", 3, 4);
}

CameraCalibration ParseOrThrow(const YAML::Node& node, const std::string& file,
                               const std::string& field_prefix) {
  StrictYaml root(node, file, field_prefix);
  root.AllowOnly({"image_width", "image_height", "camera_name", "camera_matrix", "distortion_model",
                  "distortion_coefficients", "rectification_matrix", "projection_matrix"});
  CameraCalibration calibration;
  calibration.camera_name = root.TextOr("camera_name", "");
  ReadImageSize(root, calibration);
  ReadCameraMatrix(root, calibration);
  ReadDistortion(root, calibration);
  SkipOptionalRosMatrices(root);
  root.Finish();
  return calibration;
}

}  // namespace

bool CameraCalibration::HasDistortion() const {
  return std::any_of(distortion.begin(), distortion.end(), [](double k) { return k != 0.0; });
}

Result<CameraCalibration> ParseCameraCalibration(const YAML::Node& node, const std::string& file,
                                                 const std::string& field_prefix) {
  try {
    return ParseOrThrow(node, file, field_prefix);
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  } catch (const YAML::Exception& error) {
    return Status::Error(file + ": " + error.what());
  }
}

Result<CameraCalibration> LoadCameraCalibration(const std::string& path) {
  YAML::Node node;
  try {
    node = LoadYamlFile(path, "the camera file");
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  }
  return ParseCameraCalibration(node, path, "");
}

render::PinholeModel ToPinholeModel(const CameraCalibration& calibration, double near_m,
                                    double far_m) {
  render::PinholeModel model;
  model.width_px = calibration.width_px;
  model.height_px = calibration.height_px;
  model.fx_px = calibration.fx_px;
  model.fy_px = calibration.fy_px;
  model.cx_px = calibration.cx_px;
  model.cy_px = calibration.cy_px;
  model.near_m = near_m;
  model.far_m = far_m;
  return model;
}

CameraIntrinsics ToCameraIntrinsics(const CameraCalibration& calibration) {
  CameraIntrinsics intrinsics;
  intrinsics.width_px = calibration.width_px;
  intrinsics.height_px = calibration.height_px;
  intrinsics.fx_px = calibration.fx_px;
  intrinsics.fy_px = calibration.fy_px;
  intrinsics.cx_px = calibration.cx_px;
  intrinsics.cy_px = calibration.cy_px;
  for (std::size_t i = 0; i < intrinsics.distortion.size() && i < calibration.distortion.size();
       ++i) {
    intrinsics.distortion[i] = calibration.distortion[i];
  }
  return intrinsics;
}

}  // namespace vireloc::sim
