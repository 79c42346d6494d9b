// Bounds of serialized messages before roscpp reads them (ros/bag/message_layout.hpp):
// every message type the reader takes passes as roscpp serializes it; a length that
// claims more than is there, a message cut short or with bytes left over is refused.
#include "ros/bag/message_layout.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/serialization.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

namespace vireloc::ros1 {
namespace {

template <typename T>
std::vector<std::uint8_t> Serialized(const T& message) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(message));
  ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(stream, message);
  return bytes;
}

template <typename T>
void RequireRoundBounds(const T& message, MessageLayout layout) {
  std::vector<std::uint8_t> bytes = Serialized(message);
  REQUIRE(CheckMessageLayout(bytes.data(), bytes.size(), layout).ok());
  CHECK_FALSE(CheckMessageLayout(bytes.data(), bytes.size() - 1, layout).ok());  // cut short
  bytes.push_back(0);
  CHECK_FALSE(CheckMessageLayout(bytes.data(), bytes.size(), layout).ok());  // one byte over
}

}  // namespace

TEST_CASE("message layout: every type the reader takes passes as roscpp writes it", "[ros]") {
  sensor_msgs::Image image;
  image.header.frame_id = "cam_optical";
  image.encoding = "rgb8";
  image.width = 2;
  image.height = 1;
  image.step = 6;
  image.data.assign(6, 9);
  RequireRoundBounds(image, MessageLayout::kImage);
  sensor_msgs::CompressedImage compressed;
  compressed.format = "png";
  compressed.data.assign(40, 1);
  RequireRoundBounds(compressed, MessageLayout::kCompressedImage);
  sensor_msgs::CameraInfo info;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.1);
  RequireRoundBounds(info, MessageLayout::kCameraInfo);
  tf2_msgs::TFMessage tf;
  tf.transforms.resize(3);
  tf.transforms[1].child_frame_id = "base_link";
  RequireRoundBounds(tf, MessageLayout::kTfMessage);
  std_msgs::String text;
  text.data = "[]";
  RequireRoundBounds(text, MessageLayout::kString);
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = "map";
  RequireRoundBounds(pose, MessageLayout::kPoseStamped);
  nav_msgs::Odometry odometry;
  odometry.child_frame_id = "base_link";
  RequireRoundBounds(odometry, MessageLayout::kOdometry);
}

TEST_CASE("message layout: an image whose data length claims 4 GiB is refused", "[ros]") {
  sensor_msgs::Image image;
  image.encoding = "mono8";
  image.data.assign(4, 0);
  std::vector<std::uint8_t> bytes = Serialized(image);
  const std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(&bytes[bytes.size() - 4 - 4], &huge, 4);  // the data array's length
  const Status refused = CheckMessageLayout(bytes.data(), bytes.size(), MessageLayout::kImage);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message().find("do not hold the message") != std::string::npos);
}

}  // namespace vireloc::ros1
