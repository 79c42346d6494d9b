// Bounds of a serialized ROS 1 message, checked before roscpp deserializes it. roscpp
// sizes every string and array from the 32-bit length in the bytes before it checks
// that the bytes are there, so one damaged length in a bag makes it allocate and clear
// up to 4 GiB per message (found by the `bag` fuzz target: a bag that took minutes per
// read). Only the message types the bag reader takes are described.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vireloc/status.hpp"

namespace vireloc::ros1 {

enum class MessageLayout {
  kImage,            // sensor_msgs/Image
  kCompressedImage,  // sensor_msgs/CompressedImage
  kCameraInfo,       // sensor_msgs/CameraInfo
  kTfMessage,        // tf2_msgs/TFMessage
  kString,           // std_msgs/String
  kPoseStamped,      // geometry_msgs/PoseStamped
  kOdometry,         // nav_msgs/Odometry
};

// Ok when every length-prefixed string and array fits in `size` bytes and the message
// ends exactly there; else what does not fit.
Status CheckMessageLayout(const std::uint8_t* data, std::size_t size, MessageLayout layout);

}  // namespace vireloc::ros1
