// `vireloc run --record-bag FILE`: the run as a real robot would have recorded it, a
// ROS 1 bag to replay in one's own stack (and what `vireloc map --bag` reads).
//
// Topics, for every camera NAME and LiDAR NAME of the rig (names made ROS-safe):
//   /NAME/image_raw            sensor_msgs/Image (rgb8), frame NAME_optical_frame
//   /NAME/camera_info          sensor_msgs/CameraInfo, one per image
//   /NAME/detections           std_msgs/String, the detector's boxes as the JSON of
//                              `vireloc relocalize --detections` (a vireloc topic; no
//                              Debian message package holds 2D detections), at the
//                              image's stamp; only when the scenario detects objects
//   /NAME/scan                 sensor_msgs/LaserScan, a planar LiDAR, frame NAME
//   /NAME/points               sensor_msgs/PointCloud2 (x, y, z float32), a multi-beam one
//   /tf_static                 base_link -> each sensor frame (REP 105)
//   /tf, /odom                 while mapping: map -> odom (identity: the simulated SLAM
//                              reports its map pose directly) and odom -> base_link, the
//                              SLAM's pose; nothing while the robot is lost
//   /vireloc/lost              std_msgs/Int32, the attempt's index at each relocalization
//                              attempt (the robot was put down here and asks)
//   /ground_truth/pose         geometry_msgs/PoseStamped in "world": the true base pose
//   /ground_truth/pose_in_map  the same in "map", the SLAM's frame: the right answer
// Times: the mapping frames at kBagEpochS + their run time; the attempts after the
// mapping, kAttemptGapS later and 1 s apart. The bag is LZ4-compressed and written
// atomically (a temporary beside it, renamed by Finish; removed if the run fails).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/session/session_recorder.hpp"

namespace rosbag {
class Bag;
}
namespace ros {
class Time;
}

namespace vireloc::ros1 {

// 2023-11-14 22:13:20 UTC: a fixed start, so a scenario's bag is the same every run.
inline constexpr double kBagEpochS = 1'700'000'000.0;
inline constexpr double kAttemptGapS = 10.0;

class BagSessionRecorder : public sim::SessionRecorder {
 public:
  explicit BagSessionRecorder(std::string path);
  ~BagSessionRecorder() override;

  Status Begin(const sim::RigConfig& rig) override;
  Status Record(const sim::RecordedInstant& instant) override;
  Status Finish() override;

 private:
  // Each writes at `stamp` (rosbag throws on an I/O error: Record catches it); the two
  // with a Status refuse an index the rig does not have.
  Status WriteCameras(const sim::RecordedInstant& instant, const ros::Time& stamp);
  Status WriteLidars(const sim::RecordedInstant& instant, const ros::Time& stamp);
  void WriteTruth(const sim::RecordedInstant& instant, const ros::Time& stamp);
  void WriteSlamPose(const Pose& X_MB, const ros::Time& stamp);

  std::string path_, temp_path_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::vector<std::string> camera_names_, lidar_names_;
  std::vector<sim::LidarMount> lidars_;
  double last_mapping_s_ = 0;
  // The mounts (child frame, pose in base_link), written to /tf_static with the first instant.
  std::vector<std::pair<std::string, Pose>> mounts_;
  bool mounts_written_ = false;
};

// "front cam" -> "front_cam": letters, digits and '_' only, not starting with a digit.
std::string RosName(const std::string& name);

}  // namespace vireloc::ros1
