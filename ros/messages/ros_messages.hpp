// Translations between the SDK's types and ROS 1 messages, done once at the boundary.
// Frames follow REP 103 / 105: a camera's image frame is its optical frame (z along the
// optical axis, x right, y down), which is the SDK's camera frame C, so a tf from
// base_link to the image's frame_id is the SDK's X_BC as it is.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <string>

#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/sensor_files.hpp"
#include "vireloc/status.hpp"

namespace vireloc::ros1 {

// ROS time from seconds; an error below ros::TIME_MIN or beyond what it holds.
Result<ros::Time> ToRosTime(double seconds);

geometry_msgs::Transform ToTransformMsg(const Pose& X_AB);
geometry_msgs::Pose ToPoseMsg(const Pose& X_AB);
// Errors (naming `where`) on a non-finite value or a quaternion far from unit length;
// a nearly unit quaternion is normalised.
Result<Pose> FromTransformMsg(const geometry_msgs::Transform& msg, const std::string& where);
Result<Pose> FromPoseMsg(const geometry_msgs::Pose& msg, const std::string& where);

// The camera_info of an unrectified camera: K, the distortion model and coefficients,
// R = I and P = [K | 0].
sensor_msgs::CameraInfo ToCameraInfoMsg(const CameraIntrinsics& intrinsics);
// K, the size and the distortion; errors name `where` and the field.
Result<CameraIntrinsics> FromCameraInfoMsg(const sensor_msgs::CameraInfo& msg,
                                           const std::string& where);

// A raw image message (rgb8, bgr8 or mono8, as the view is), pixels copied.
sensor_msgs::Image ToImageMsg(const ImageView& image);
// Any encoding cv_bridge converts to 8-bit colour or grey (mono8/16, rgb8, bgr8, rgba8,
// bgra8, bayer_*), as an owned image; errors name `where` and the encoding.
Result<Image> FromImageMsg(const sensor_msgs::Image& msg, const std::string& where);
// A JPEG or PNG CompressedImage; errors name `where`.
Result<Image> FromCompressedImageMsg(const sensor_msgs::CompressedImage& msg,
                                     const std::string& where);

}  // namespace vireloc::ros1
