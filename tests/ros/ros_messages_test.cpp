// ROS messages <-> SDK types (ros/messages/ros_messages.hpp): round trips and every refusal.
#include "ros/messages/ros_messages.hpp"

#include <sensor_msgs/image_encodings.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

namespace vireloc::ros1 {
namespace {

Pose SomePose() {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(1.5, -2.25, 0.3);
  return X;
}

CameraIntrinsics SomeIntrinsics() {
  CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx_px = 500;
  k.fy_px = 510;
  k.cx_px = 320.5;
  k.cy_px = 240.25;
  k.distortion = {0.1, -0.05, 0.001, 0.002, 0.01, 0, 0, 0};
  return k;
}

}  // namespace

TEST_CASE("ros messages: a pose survives Transform and Pose messages", "[ros]") {
  const Pose X = SomePose();
  auto from_transform = FromTransformMsg(ToTransformMsg(X), "t");
  auto from_pose = FromPoseMsg(ToPoseMsg(X), "p");
  REQUIRE(from_transform.ok());
  REQUIRE(from_pose.ok());
  CHECK(from_transform->isApprox(X, 1e-12));
  CHECK(from_pose->isApprox(X, 1e-12));
}

TEST_CASE("ros messages: non-finite values and non-unit quaternions are refused", "[ros]") {
  geometry_msgs::Transform t = ToTransformMsg(SomePose());
  t.translation.x = std::nan("");
  auto refused = FromTransformMsg(t, "/tf at 3 s");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message() == "/tf at 3 s: pose has a non-finite value");
  t = ToTransformMsg(SomePose());
  t.rotation.w *= 2;
  refused = FromTransformMsg(t, "/tf at 3 s");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message().find("not a unit quaternion") != std::string::npos);
  // Nearly unit (a float-printed quaternion) is normalised, not refused.
  t = ToTransformMsg(Pose::Identity());
  t.rotation.w = 1.0004;
  auto accepted = FromTransformMsg(t, "x");
  REQUIRE(accepted.ok());
  CHECK(accepted->linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST_CASE("ros messages: camera_info round trip for each distortion model", "[ros]") {
  for (DistortionModel model : {DistortionModel::kPlumbBob, DistortionModel::kRationalPolynomial,
                                DistortionModel::kEquidistant}) {
    CameraIntrinsics k = SomeIntrinsics();
    k.distortion_model = model;
    if (model == DistortionModel::kRationalPolynomial) k.distortion[6] = 0.003;
    if (model == DistortionModel::kEquidistant)
      k.distortion = {0.1, 0.02, -0.01, 0.004, 0, 0, 0, 0};
    const sensor_msgs::CameraInfo msg = ToCameraInfoMsg(k);
    CHECK(msg.distortion_model == ToString(model));
    CHECK(msg.P[0] == k.fx_px);
    auto back = FromCameraInfoMsg(msg, "/cam/camera_info");
    REQUIRE(back.ok());
    CHECK(back->width_px == k.width_px);
    CHECK(back->height_px == k.height_px);
    CHECK(back->fx_px == k.fx_px);
    CHECK(back->cy_px == k.cy_px);
    CHECK(back->distortion_model == model);
    CHECK(back->distortion == k.distortion);
  }
}

TEST_CASE("ros messages: a camera_info that is no pinhole camera is refused by field", "[ros]") {
  sensor_msgs::CameraInfo msg = ToCameraInfoMsg(SomeIntrinsics());
  msg.K[1] = 0.5;  // skew
  auto refused = FromCameraInfoMsg(msg, "/cam/camera_info");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message().find("/cam/camera_info: K: must be") == 0);
  msg = ToCameraInfoMsg(SomeIntrinsics());
  msg.width = 0;
  CHECK_FALSE(FromCameraInfoMsg(msg, "c").ok());
  msg = ToCameraInfoMsg(SomeIntrinsics());
  msg.distortion_model = "fisheye";
  refused = FromCameraInfoMsg(msg, "c");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message().find("distortion_model = \"fisheye\"") != std::string::npos);
  msg = ToCameraInfoMsg(SomeIntrinsics());
  msg.D.push_back(0.1);  // six for plumb_bob
  CHECK_FALSE(FromCameraInfoMsg(msg, "c").ok());
  msg.D.assign(2, 0.0);  // fewer: the rest are zero
  REQUIRE(FromCameraInfoMsg(msg, "c").ok());
  CHECK(FromCameraInfoMsg(msg, "c")->distortion[4] == 0);
}

TEST_CASE("ros messages: images in every 8-bit layout arrive as grey or RGB", "[ros]") {
  namespace enc = sensor_msgs::image_encodings;
  const std::vector<std::uint8_t> rgb = {10, 20, 30, 40, 50, 60};  // 2 x 1
  Image source{2, 1, PixelFormat::kRgb8, rgb};
  sensor_msgs::Image msg = ToImageMsg(source.view());
  CHECK(msg.encoding == enc::RGB8);
  CHECK(msg.step == 6);
  auto back = FromImageMsg(msg, "/cam/image_raw at 1 s");
  REQUIRE(back.ok());
  CHECK(back->format == PixelFormat::kRgb8);
  CHECK(back->pixels == rgb);
  // bgr8 is turned round into RGB.
  msg.encoding = enc::BGR8;
  back = FromImageMsg(msg, "x");
  REQUIRE(back.ok());
  CHECK(back->pixels == std::vector<std::uint8_t>{30, 20, 10, 60, 50, 40});
  // mono16 is scaled into mono8.
  sensor_msgs::Image mono;
  mono.width = 2;
  mono.height = 1;
  mono.encoding = enc::MONO16;
  mono.step = 4;
  mono.data = {0x00, 0x00, 0xff, 0xff};  // little-endian 0 and 65535
  back = FromImageMsg(mono, "x");
  REQUIRE(back.ok());
  CHECK(back->format == PixelFormat::kGray8);
  CHECK(back->pixels == std::vector<std::uint8_t>{0, 255});
}

TEST_CASE("ros messages: a damaged image message is refused before cv_bridge reads it", "[ros]") {
  Image source{2, 2, PixelFormat::kGray8, {1, 2, 3, 4}};
  sensor_msgs::Image msg = ToImageMsg(source.view());
  msg.data.pop_back();
  auto refused = FromImageMsg(msg, "/cam/image_raw at 2 s");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message() == "/cam/image_raw at 2 s: image data is 3 bytes, step x height says 4");
  msg = ToImageMsg(source.view());
  msg.step = 1;  // shorter than a row
  msg.data.resize(2);
  CHECK_FALSE(FromImageMsg(msg, "x").ok());
  msg = ToImageMsg(source.view());
  msg.encoding = "yuv9";
  refused = FromImageMsg(msg, "x");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message().find("\"yuv9\"") != std::string::npos);
  msg = ToImageMsg(source.view());
  msg.width = 100000;
  CHECK_FALSE(FromImageMsg(msg, "x").ok());
}

TEST_CASE("ros messages: compressed PNG decodes and garbage does not", "[ros]") {
  cv::Mat bgr(3, 4, CV_8UC3, cv::Scalar(200, 100, 50));  // B, G, R
  std::vector<std::uint8_t> png;
  REQUIRE(cv::imencode(".png", bgr, png));
  sensor_msgs::CompressedImage msg;
  msg.format = "png";
  msg.data = png;
  auto decoded = FromCompressedImageMsg(msg, "/cam/image_raw/compressed at 1 s");
  REQUIRE(decoded.ok());
  CHECK(decoded->width_px == 4);
  CHECK(decoded->height_px == 3);
  CHECK(decoded->format == PixelFormat::kRgb8);
  CHECK(decoded->pixels[0] == 50);  // R first
  msg.data = {1, 2, 3, 4};
  auto refused = FromCompressedImageMsg(msg, "/c at 1 s");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message().find("/c at 1 s: compressed image") == 0);
  msg.data.clear();
  CHECK_FALSE(FromCompressedImageMsg(msg, "x").ok());
}

TEST_CASE("ros messages: ROS time refuses what it cannot hold", "[ros]") {
  REQUIRE(ToRosTime(1700000000.25).ok());
  CHECK(ToRosTime(1700000000.25)->toNSec() == 1700000000250000000ULL);
  CHECK_FALSE(ToRosTime(0).ok());
  CHECK_FALSE(ToRosTime(-1).ok());
  CHECK_FALSE(ToRosTime(std::nan("")).ok());
  CHECK_FALSE(ToRosTime(1e12).ok());
}

}  // namespace vireloc::ros1
