// Reads a robot's ROS 1 bag for the SDK, in two ways:
//  - ReadMappingBag: what a mapping robot recorded, frame by frame for vireloc::Mapper:
//    each camera's images (raw or compressed) with its CameraInfo and its mounting from
//    the tf tree, the SLAM pose interpolated at the image's time (from tf, e.g. map ->
//    base_link through odom, or from a pose topic), optionally a detector's output.
//  - ReadQueryBag: the moments a robot asked where it is (the messages of a trigger
//    topic, /vireloc/lost in bags `vireloc run --record-bag` writes), each with every
//    camera's image nearest that moment, for vireloc::Relocalizer.
//
// Mapping: images of several cameras stamped within `max_camera_skew_s` of each other are
// one frame. An image before the first or after the last pose sample is skipped and
// counted (the robot had no SLAM pose then, e.g. while it was lost); a gap between pose
// samples longer than `max_pose_gap_s` around an image is an error naming the time.
//
// Errors name the bag and the topic, frame or time: not a bag (or truncated), a topic
// missing or of another type, no CameraInfo, no tf to a camera's frame, a pose gap, an
// image that does not decode. An error from a callback stops the reading and is returned.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/sensor_files.hpp"
#include "vireloc/status.hpp"

namespace vireloc::ros1 {

struct BagCameraTopics {
  std::string image_topic;  // sensor_msgs/Image or sensor_msgs/CompressedImage
  // sensor_msgs/CameraInfo; empty: the image topic's sibling "camera_info"
  // (/cam/image_raw and /cam/image_raw/compressed -> /cam/camera_info, the
  // image_transport convention)
  std::string info_topic;
  // std_msgs/String holding the detections JSON of vireloc/detections_json.hpp, one message per
  // image at the image's stamp; empty: no detections for this camera
  std::string detections_topic;
};

struct BagMappingOptions {
  std::vector<BagCameraTopics> cameras;  // at least one
  std::string map_frame = "map";         // the SLAM's map frame (the SDK's W)
  std::string base_frame = "base_link";  // the robot base B
  // nav_msgs/Odometry or geometry_msgs/PoseStamped of the base in map_frame; empty: tf
  std::string pose_topic;
  double max_pose_gap_s = 0.5;
  double max_camera_skew_s = 0.005;
};

struct BagQueryOptions {
  std::vector<BagCameraTopics> cameras;  // at least one
  std::string base_frame = "base_link";
  std::string trigger_topic = "/vireloc/lost";  // any type; its messages' times
  double max_image_dt_s = 0.1;  // each camera's nearest image at most this far from it
};

// "/cam/image_raw" -> "/cam/camera_info"; "/cam/image_raw/compressed" (image_transport's
// compressed stream) -> "/cam/camera_info" too.
std::string SiblingCameraInfoTopic(const std::string& image_topic);

// "a,b" -> {"a", "b"}; "a,,b" keeps the empty entry (a default), "" is no entry: topic
// lists, one entry per camera, as the CLI and the node take them.
std::vector<std::string> SplitTopicList(const std::string& text);

struct BagCameraImage {
  int camera = 0;  // index into the options' cameras
  double stamp_s = 0;
  Image image;
  std::optional<std::string> detections_json;  // when the camera has a detections topic
};

struct BagFrame {
  double time_s = 0;             // the first image's stamp (a query: the trigger's time)
  Pose X_WB = Pose::Identity();  // mapping only
  std::vector<BagCameraImage> images;
};

struct BagCamera {
  std::string frame_id;  // the images' frame (an optical frame)
  CameraIntrinsics intrinsics;
  Pose X_BC = Pose::Identity();
};

struct BagReadSummary {
  std::vector<BagCamera> cameras;            // in the options' order
  int images = 0;                            // read from the camera topics
  int frames = 0;                            // handed over (mapping frames or queries)
  int images_without_pose = 0;               // mapping: outside the pose source's time span
  int triggers_without_images = 0;           // queries: no image of some camera near enough
  double first_pose_s = 0, last_pose_s = 0;  // mapping
};

using BagCamerasCallback = std::function<Status(const std::vector<BagCamera>&)>;
using BagFrameCallback = std::function<Status(const BagFrame&)>;

// `on_cameras` is called once before the first frame with the cameras as the bag
// describes them.
Result<BagReadSummary> ReadMappingBag(const std::string& path, const BagMappingOptions& options,
                                      const BagCamerasCallback& on_cameras,
                                      const BagFrameCallback& on_frame);
Result<BagReadSummary> ReadQueryBag(const std::string& path, const BagQueryOptions& options,
                                    const BagCamerasCallback& on_cameras,
                                    const BagFrameCallback& on_query);

}  // namespace vireloc::ros1
