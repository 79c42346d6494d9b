// ROS camera_info YAML through OpenCV's FileStorage (YAML without the %YAML header),
// images through imgcodecs.
#include "vireloc/sensor_files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/jpeg_completeness.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc {
namespace {

Result<std::vector<double>> ReadMatrix(const cv::FileNode& root, const std::string& file,
                                       const char* field, int rows, int cols) {
  const cv::FileNode node = root[field];
  if (node.empty() || !node.isMap())
    return Status::Error(file + ": " + field + ": missing (a rows/cols/data map)");
  const cv::FileNode data = node["data"];
  // Compared as read, not cast to int: an empty or huge value reads as up to 1.8e308,
  // which no int holds (undefined behaviour to cast; found by the camera_info fuzz target).
  if (node["rows"].real() != rows || node["cols"].real() != cols || !data.isSeq() ||
      data.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) {
    return Status::Error(file + ": " + field + ": must be " + std::to_string(rows) + "x" +
                         std::to_string(cols));
  }
  std::vector<double> values;
  for (const cv::FileNode& value : data) {
    if (!value.isReal() && !value.isInt())
      return Status::Error(file + ": " + field + ".data: must be numbers");
    values.push_back(value.real());
    if (!std::isfinite(values.back()))
      return Status::Error(file + ": " + field + ".data: must be finite");
  }
  return values;
}

// Larger than any camera's side, small enough for int pixel arithmetic.
constexpr int kMaxCameraSidePx = 65536;

Result<CameraInfo> ParseCameraInfo(const cv::FileNode& root, const std::string& file,
                                   int camera_id) {
  CameraInfo info;
  info.camera_id = camera_id;
  if (root["camera_name"].isString()) info.name = root["camera_name"].string();
  CameraIntrinsics& k = info.intrinsics;
  // Checked as read: a double beyond int's range is undefined behaviour to cast.
  const double width = root["image_width"].real(), height = root["image_height"].real();
  if (!(width >= 1 && width <= kMaxCameraSidePx && height >= 1 && height <= kMaxCameraSidePx)) {
    return Status::Error(file + ": image_width, image_height: must be given, in [1, " +
                         std::to_string(kMaxCameraSidePx) + "]");
  }
  k.width_px = static_cast<int>(width);
  k.height_px = static_cast<int>(height);
  auto matrix = ReadMatrix(root, file, "camera_matrix", 3, 3);
  if (!matrix.ok()) return matrix.status();
  const std::vector<double>& m = *matrix;
  k.fx_px = m[0];
  k.cx_px = m[2];
  k.fy_px = m[4];
  k.cy_px = m[5];
  if (!(k.fx_px > 0 && k.fy_px > 0) || m[1] != 0 || m[3] != 0 || m[6] != 0 || m[7] != 0 ||
      m[8] != 1) {
    return Status::Error(file +
                         ": camera_matrix: must be [fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0");
  }
  const std::string model =
      root["distortion_model"].isString() ? root["distortion_model"].string() : "";
  if (!DistortionModelFromString(model, &k.distortion_model)) {
    return Status::Error(file + ": distortion_model = \"" + model +
                         "\": must be plumb_bob, rational_polynomial or equidistant");
  }
  auto coefficients = ReadMatrix(root, file, "distortion_coefficients", 1,
                                 DistortionCoefficientCount(k.distortion_model));
  if (!coefficients.ok()) return Status::Error(coefficients.message() + " for " + model);
  std::copy(coefficients->begin(), coefficients->end(), k.distortion.begin());
  return info;
}

}  // namespace

Result<CameraInfo> LoadCameraInfoFile(const std::string& path, int camera_id) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return Status::Error(path + ": no such file");
  auto bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  // OpenCV's reader wants its "%YAML:1.0" directive, which ROS files do not carry.
  std::string text(bytes->begin(), bytes->end());
  if (text.rfind("%YAML", 0) != 0) text = "%YAML:1.0\n" + text;
  try {
    cv::FileStorage storage(
        text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!storage.isOpened()) return Status::Error(path + ": cannot read as YAML");
    return ParseCameraInfo(storage.root(), path, camera_id);
  } catch (const cv::Exception& e) {
    return Status::Error(path + ": not a camera_info YAML file: " + e.msg);
  }
}

ImageView Image::view() const {
  const int channels = format == PixelFormat::kGray8 ? 1 : 3;
  return {width_px, height_px, static_cast<std::size_t>(width_px) * channels, format,
          pixels.empty() ? nullptr : pixels.data()};
}

Result<Image> LoadGrayImageFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    return Status::Error(path + ": no such image file");
  auto bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  if (!internal::JpegEndsWithEoi(*bytes))
    return Status::Error(path + ": truncated JPEG (no end-of-image marker FF D9 at its end)");
  cv::Mat gray;
  try {
    gray = cv::imdecode(*bytes, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    return Status::Error(path + ": cannot read image: " + e.msg);
  }
  if (gray.empty()) return Status::Error(path + ": cannot read image (not a PNG/JPEG, or damaged)");
  Image image;
  image.width_px = gray.cols;
  image.height_px = gray.rows;
  image.format = PixelFormat::kGray8;
  image.pixels.resize(static_cast<std::size_t>(gray.cols) * gray.rows);
  for (int row = 0; row < gray.rows; ++row) {
    std::copy(gray.ptr<std::uint8_t>(row), gray.ptr<std::uint8_t>(row) + gray.cols,
              image.pixels.begin() + static_cast<std::ptrdiff_t>(row) * gray.cols);
  }
  return image;
}

}  // namespace vireloc
