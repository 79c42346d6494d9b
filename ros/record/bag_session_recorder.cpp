#include "ros/record/bag_session_recorder.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "ros/messages/ros_messages.hpp"
#include "vireloc/detections_json.hpp"

namespace vireloc::ros1 {
namespace {

constexpr const char* kMapFrame = "map";
constexpr const char* kOdomFrame = "odom";
constexpr const char* kBaseFrame = "base_link";
constexpr const char* kWorldFrame = "world";

std::string OpticalFrame(const std::string& camera) { return camera + "_optical_frame"; }

geometry_msgs::TransformStamped Stamped(const Pose& X_AB, const std::string& parent,
                                        const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform = ToTransformMsg(X_AB);
  return t;
}

sensor_msgs::LaserScan LaserScanOf(const render::LidarModel& model, const render::LidarScan& scan) {
  sensor_msgs::LaserScan msg;
  msg.angle_min = static_cast<float>(model.azimuth_start_rad);
  msg.angle_increment = static_cast<float>(model.azimuth_step_rad);
  msg.angle_max = static_cast<float>(model.azimuth_start_rad +
                                     model.azimuth_step_rad * (model.azimuth_count - 1));
  msg.range_min = static_cast<float>(model.min_range_m);
  msg.range_max = static_cast<float>(model.max_range_m);
  msg.ranges.reserve(scan.ranges_m.size());
  // REP 117: a ray without a return reads +inf (nothing within range).
  for (float range : scan.ranges_m)
    msg.ranges.push_back(std::isfinite(range) ? range : std::numeric_limits<float>::infinity());
  return msg;
}

sensor_msgs::PointCloud2 PointCloudOf(const render::LidarScan& scan) {
  sensor_msgs::PointCloud2 msg;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  std::size_t returns = 0;
  for (const Eigen::Vector3f& p : scan.points_L) returns += p.allFinite();
  modifier.resize(returns);
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x"), y(msg, "y"), z(msg, "z");
  for (const Eigen::Vector3f& p : scan.points_L) {
    if (!p.allFinite()) continue;
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x, ++y, ++z;
  }
  msg.height = 1;
  msg.is_dense = true;
  return msg;
}

}  // namespace

std::string RosName(const std::string& name) {
  std::string out;
  for (unsigned char c : name) out += std::isalnum(c) || c == '_' ? static_cast<char>(c) : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "s_" + out;
  return out;
}

BagSessionRecorder::BagSessionRecorder(std::string path) : path_(std::move(path)) {}

BagSessionRecorder::~BagSessionRecorder() {
  if (!bag_) return;
  // Not finished: the run failed; leave no half recording behind.
  try {
    bag_->close();
  } catch (const std::exception&) {
  }
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
}

Status BagSessionRecorder::Begin(const sim::RigConfig& rig) {
  temp_path_ = path_ + ".tmp." + std::to_string(::getpid());
  bag_ = std::make_unique<rosbag::Bag>();
  try {
    bag_->open(temp_path_, rosbag::bagmode::Write);
    bag_->setCompression(rosbag::compression::LZ4);
  } catch (const std::exception& error) {
    bag_.reset();
    return Status::Error(path_ + ": cannot write the bag: " + error.what());
  }
  for (const sim::CameraMount& camera : rig.cameras) camera_names_.push_back(RosName(camera.name));
  for (const sim::LidarMount& lidar : rig.lidars) lidar_names_.push_back(RosName(lidar.name));
  lidars_ = rig.lidars;
  for (std::size_t c = 0; c < rig.cameras.size(); ++c)
    mounts_.emplace_back(OpticalFrame(camera_names_[c]), rig.cameras[c].X_BC);
  for (std::size_t l = 0; l < rig.lidars.size(); ++l)
    mounts_.emplace_back(lidar_names_[l], rig.lidars[l].X_BL);
  return Status::Ok();
}

Status BagSessionRecorder::Record(const sim::RecordedInstant& instant) {
  if (!bag_) return Status::Error(path_ + ": Record before Begin");
  // Attempts keep their own clock; they follow the mapping in the bag.
  const double run_s =
      instant.attempt < 0 ? instant.time_s : last_mapping_s_ + kAttemptGapS + instant.time_s;
  if (instant.attempt < 0) last_mapping_s_ = instant.time_s;
  const double time_s = kBagEpochS + run_s;
  auto stamp = ToRosTime(time_s);
  if (!stamp.ok()) return Status::Error(path_ + ": " + stamp.message());
  try {
    if (!mounts_written_) {  // latched: once, at the start
      tf2_msgs::TFMessage mounts;
      for (const auto& [frame, X_BS] : mounts_)
        mounts.transforms.push_back(Stamped(X_BS, kBaseFrame, frame, *stamp));
      bag_->write("/tf_static", *stamp, mounts);
      mounts_written_ = true;
    }
    if (instant.X_MB_slam) WriteSlamPose(*instant.X_MB_slam, *stamp);
    if (instant.attempt >= 0) {
      std_msgs::Int32 lost;
      lost.data = instant.attempt;
      bag_->write("/vireloc/lost", *stamp, lost);
    }
    WriteTruth(instant, *stamp);
    if (Status s = WriteCameras(instant, *stamp); !s.ok()) return s;
    return WriteLidars(instant, *stamp);
  } catch (const std::exception& error) {  // rosbag::BagIOException: disk full, ...
    return Status::Error(path_ + ": cannot write the bag: " + error.what());
  }
}

void BagSessionRecorder::WriteSlamPose(const Pose& X_MB, const ros::Time& stamp) {
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(Stamped(Pose::Identity(), kMapFrame, kOdomFrame, stamp));
  tf.transforms.push_back(Stamped(X_MB, kOdomFrame, kBaseFrame, stamp));
  bag_->write("/tf", stamp, tf);
  nav_msgs::Odometry odometry;
  odometry.header.stamp = stamp;
  odometry.header.frame_id = kOdomFrame;
  odometry.child_frame_id = kBaseFrame;
  odometry.pose.pose = ToPoseMsg(X_MB);
  bag_->write("/odom", stamp, odometry);
}

void BagSessionRecorder::WriteTruth(const sim::RecordedInstant& instant, const ros::Time& stamp) {
  geometry_msgs::PoseStamped truth;
  truth.header.stamp = stamp;
  truth.header.frame_id = kWorldFrame;
  truth.pose = ToPoseMsg(instant.X_WB_true);
  bag_->write("/ground_truth/pose", stamp, truth);
  truth.header.frame_id = kMapFrame;
  truth.pose = ToPoseMsg(instant.X_MB_true);
  bag_->write("/ground_truth/pose_in_map", stamp, truth);
}

Status BagSessionRecorder::WriteCameras(const sim::RecordedInstant& instant,
                                        const ros::Time& stamp) {
  for (const CameraImage& view : *instant.cameras) {
    const std::size_t c = static_cast<std::size_t>(view.camera.camera_id);
    if (c >= camera_names_.size())
      return Status::Error(path_ + ": camera id " + std::to_string(c) + " is not in the rig");
    const std::string topic = "/" + camera_names_[c];
    sensor_msgs::Image image = ToImageMsg(view.image);
    image.header.stamp = stamp;
    image.header.frame_id = OpticalFrame(camera_names_[c]);
    bag_->write(topic + "/image_raw", stamp, image);
    sensor_msgs::CameraInfo info = ToCameraInfoMsg(view.camera.intrinsics);
    info.header = image.header;
    bag_->write(topic + "/camera_info", stamp, info);
    if (view.detections) {
      std_msgs::String detections;
      detections.data = DetectionsToJson(*view.detections);
      bag_->write(topic + "/detections", stamp, detections);
    }
  }
  return Status::Ok();
}

Status BagSessionRecorder::WriteLidars(const sim::RecordedInstant& instant,
                                       const ros::Time& stamp) {
  for (const sim::LidarCapture& capture : *instant.lidars) {
    const std::size_t l = static_cast<std::size_t>(capture.lidar_index);
    if (l >= lidars_.size())
      return Status::Error(path_ + ": LiDAR " + std::to_string(l) + " is not in the rig");
    const render::LidarModel& model = lidars_[l].model;
    const std::string topic = "/" + lidar_names_[l];
    std_msgs::Header header;
    header.stamp = stamp;
    header.frame_id = lidar_names_[l];
    if (model.RingCount() == 1) {
      sensor_msgs::LaserScan scan = LaserScanOf(model, capture.scan);
      scan.header = header;
      bag_->write(topic + "/scan", stamp, scan);
    } else {
      sensor_msgs::PointCloud2 cloud = PointCloudOf(capture.scan);
      cloud.header = header;
      bag_->write(topic + "/points", stamp, cloud);
    }
  }
  return Status::Ok();
}

Status BagSessionRecorder::Finish() {
  if (!bag_) return Status::Error(path_ + ": Finish before Begin");
  try {
    bag_->close();
  } catch (const std::exception& error) {
    return Status::Error(path_ + ": cannot write the bag: " + error.what());
  }
  bag_.reset();
  std::error_code error;
  std::filesystem::rename(temp_path_, path_, error);
  if (error) {
    std::filesystem::remove(temp_path_, error);
    return Status::Error(path_ + ": cannot write the bag: " + error.message());
  }
  return Status::Ok();
}

}  // namespace vireloc::ros1
