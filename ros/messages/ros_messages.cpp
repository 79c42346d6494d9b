#include "ros/messages/ros_messages.hpp"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vireloc::ros1 {
namespace {

// Beyond this a message is taken for damage, not a camera (the camera_info YAML
// reader's bound too).
constexpr std::uint32_t kMaxImageSidePx = 65536;
constexpr double kUnitQuaternionTolerance = 1e-3;

Result<Pose> PoseFrom(double x, double y, double z, double qx, double qy, double qz, double qw,
                      const std::string& where) {
  for (double v : {x, y, z, qx, qy, qz, qw}) {
    if (!std::isfinite(v)) return Status::Error(where + ": pose has a non-finite value");
  }
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  if (std::abs(q.norm() - 1.0) > kUnitQuaternionTolerance) {
    return Status::Error(where + ": orientation is not a unit quaternion (norm " +
                         std::to_string(q.norm()) + ")");
  }
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// An 8-bit grey or RGB cv::Mat as an owned SDK image.
Image ImageFromMat(const cv::Mat& mat, PixelFormat format) {
  Image image;
  image.width_px = mat.cols;
  image.height_px = mat.rows;
  image.format = format;
  const std::size_t row_bytes = static_cast<std::size_t>(mat.cols) * mat.elemSize();
  image.pixels.resize(row_bytes * mat.rows);
  for (int r = 0; r < mat.rows; ++r)
    std::memcpy(&image.pixels[r * row_bytes], mat.ptr(r), row_bytes);
  return image;
}

}  // namespace

Result<ros::Time> ToRosTime(double seconds) {
  if (!std::isfinite(seconds) || seconds < ros::TIME_MIN.toSec() ||
      seconds > ros::TIME_MAX.toSec()) {
    return Status::Error("time " + std::to_string(seconds) +
                         " s: must be within ROS time's range (after 0)");
  }
  return ros::Time(seconds);
}

geometry_msgs::Transform ToTransformMsg(const Pose& X_AB) {
  geometry_msgs::Transform msg;
  const Eigen::Quaterniond q(X_AB.linear());
  msg.translation.x = X_AB.translation().x();
  msg.translation.y = X_AB.translation().y();
  msg.translation.z = X_AB.translation().z();
  msg.rotation.x = q.x();
  msg.rotation.y = q.y();
  msg.rotation.z = q.z();
  msg.rotation.w = q.w();
  return msg;
}

geometry_msgs::Pose ToPoseMsg(const Pose& X_AB) {
  const geometry_msgs::Transform t = ToTransformMsg(X_AB);
  geometry_msgs::Pose msg;
  msg.position.x = t.translation.x;
  msg.position.y = t.translation.y;
  msg.position.z = t.translation.z;
  msg.orientation = t.rotation;
  return msg;
}

Result<Pose> FromTransformMsg(const geometry_msgs::Transform& msg, const std::string& where) {
  return PoseFrom(msg.translation.x, msg.translation.y, msg.translation.z, msg.rotation.x,
                  msg.rotation.y, msg.rotation.z, msg.rotation.w, where);
}

Result<Pose> FromPoseMsg(const geometry_msgs::Pose& msg, const std::string& where) {
  return PoseFrom(msg.position.x, msg.position.y, msg.position.z, msg.orientation.x,
                  msg.orientation.y, msg.orientation.z, msg.orientation.w, where);
}

sensor_msgs::CameraInfo ToCameraInfoMsg(const CameraIntrinsics& k) {
  sensor_msgs::CameraInfo msg;
  msg.width = static_cast<std::uint32_t>(k.width_px);
  msg.height = static_cast<std::uint32_t>(k.height_px);
  msg.distortion_model = ToString(k.distortion_model);
  msg.D.assign(k.distortion.begin(),
               k.distortion.begin() + DistortionCoefficientCount(k.distortion_model));
  msg.K = {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1};
  msg.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  msg.P = {k.fx_px, 0, k.cx_px, 0, 0, k.fy_px, k.cy_px, 0, 0, 0, 1, 0};
  return msg;
}

Result<CameraIntrinsics> FromCameraInfoMsg(const sensor_msgs::CameraInfo& msg,
                                           const std::string& where) {
  CameraIntrinsics k;
  if (msg.width < 1 || msg.width > kMaxImageSidePx || msg.height < 1 ||
      msg.height > kMaxImageSidePx) {
    return Status::Error(where + ": width, height = " + std::to_string(msg.width) + ", " +
                         std::to_string(msg.height) + ": must be in [1, " +
                         std::to_string(kMaxImageSidePx) + "]");
  }
  k.width_px = static_cast<int>(msg.width);
  k.height_px = static_cast<int>(msg.height);
  const auto& K = msg.K;
  k.fx_px = K[0];
  k.cx_px = K[2];
  k.fy_px = K[4];
  k.cy_px = K[5];
  bool finite = true;
  for (double v : K) finite &= std::isfinite(v);
  if (!finite || !(k.fx_px > 0 && k.fy_px > 0) || K[1] != 0 || K[3] != 0 || K[6] != 0 ||
      K[7] != 0 || K[8] != 1) {
    return Status::Error(where + ": K: must be [fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0");
  }
  if (!DistortionModelFromString(msg.distortion_model, &k.distortion_model)) {
    return Status::Error(where + ": distortion_model = \"" + msg.distortion_model +
                         "\": must be plumb_bob, rational_polynomial or equidistant");
  }
  const auto count = static_cast<std::size_t>(DistortionCoefficientCount(k.distortion_model));
  // camera_calibration writes 5 coefficients for plumb_bob; fewer are allowed as zeros
  // (an ideal lens is often published with D empty), more are an error.
  if (msg.D.size() > count) {
    return Status::Error(where + ": D has " + std::to_string(msg.D.size()) + " coefficients; " +
                         msg.distortion_model + " takes at most " + std::to_string(count));
  }
  for (std::size_t i = 0; i < msg.D.size(); ++i) {
    if (!std::isfinite(msg.D[i])) return Status::Error(where + ": D has a non-finite value");
    k.distortion[i] = msg.D[i];
  }
  return k;
}

sensor_msgs::Image ToImageMsg(const ImageView& image) {
  namespace enc = sensor_msgs::image_encodings;
  sensor_msgs::Image msg;
  const int channels = image.format == PixelFormat::kGray8 ? 1 : 3;
  msg.width = static_cast<std::uint32_t>(image.width_px);
  msg.height = static_cast<std::uint32_t>(image.height_px);
  msg.encoding = image.format == PixelFormat::kGray8  ? enc::MONO8
                 : image.format == PixelFormat::kRgb8 ? enc::RGB8
                                                      : enc::BGR8;
  msg.is_bigendian = 0;
  msg.step = static_cast<std::uint32_t>(image.width_px * channels);
  msg.data.resize(static_cast<std::size_t>(msg.step) * msg.height);
  for (int r = 0; r < image.height_px; ++r) {
    std::memcpy(&msg.data[r * msg.step], image.data + r * image.stride_bytes, msg.step);
  }
  return msg;
}

Result<Image> FromImageMsg(const sensor_msgs::Image& msg, const std::string& where) {
  namespace enc = sensor_msgs::image_encodings;
  if (msg.width < 1 || msg.width > kMaxImageSidePx || msg.height < 1 ||
      msg.height > kMaxImageSidePx) {
    return Status::Error(where + ": image " + std::to_string(msg.width) + " x " +
                         std::to_string(msg.height) + ": each side must be in [1, " +
                         std::to_string(kMaxImageSidePx) + "]");
  }
  // cv_bridge trusts step and size; a damaged message must not make it read past data.
  if (static_cast<std::uint64_t>(msg.step) * msg.height != msg.data.size()) {
    return Status::Error(where + ": image data is " + std::to_string(msg.data.size()) +
                         " bytes, step x height says " +
                         std::to_string(static_cast<std::uint64_t>(msg.step) * msg.height));
  }
  try {
    const bool grey = enc::isMono(msg.encoding);
    if (!grey && !enc::isColor(msg.encoding) && !enc::isBayer(msg.encoding)) {
      return Status::Error(where + ": image encoding \"" + msg.encoding +
                           "\": must be mono, colour or Bayer");
    }
    if (static_cast<std::uint64_t>(msg.width) * enc::bitDepth(msg.encoding) / 8 *
            enc::numChannels(msg.encoding) >
        msg.step) {
      return Status::Error(where + ": image step " + std::to_string(msg.step) +
                           " is shorter than a row of " + msg.encoding);
    }
    const cv_bridge::CvImageConstPtr converted =
        cv_bridge::toCvCopy(msg, grey ? enc::MONO8 : enc::RGB8);
    return ImageFromMat(converted->image, grey ? PixelFormat::kGray8 : PixelFormat::kRgb8);
  } catch (const std::exception& error) {  // cv_bridge::Exception, cv::Exception
    return Status::Error(where + ": image encoding \"" + msg.encoding +
                         "\": cannot convert: " + error.what());
  }
}

Result<Image> FromCompressedImageMsg(const sensor_msgs::CompressedImage& msg,
                                     const std::string& where) {
  if (msg.data.empty()) return Status::Error(where + ": compressed image has no data");
  try {
    const cv::Mat encoded(1, static_cast<int>(msg.data.size()), CV_8UC1,
                          const_cast<std::uint8_t*>(msg.data.data()));
    const cv::Mat decoded = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
    if (decoded.empty() || decoded.depth() != CV_8U) {
      return Status::Error(where + ": compressed image (format \"" + msg.format +
                           "\") does not decode to an 8-bit image");
    }
    if (decoded.channels() == 1) return ImageFromMat(decoded, PixelFormat::kGray8);
    cv::Mat rgb;
    cv::cvtColor(decoded, rgb, decoded.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
    return ImageFromMat(rgb, PixelFormat::kRgb8);
  } catch (const cv::Exception& error) {  // e.g. a header declaring too many pixels
    return Status::Error(where + ": compressed image does not decode: " + error.what());
  }
}

}  // namespace vireloc::ros1
