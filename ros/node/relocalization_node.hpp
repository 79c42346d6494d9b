// vireloc_node: visual relocalization for a ROS 1 robot. It keeps the last images of
// every camera (with their CameraInfo, and the detector's boxes where a detections
// topic is given); when told the robot is lost (any message on ~lost_topic) it
// relocalizes with the next images of every camera, and on the ~relocalize service
// (std_srvs/Trigger) with the latest ones. It publishes
//   /initialpose       geometry_msgs/PoseWithCovarianceStamped, the best guess in
//                      ~map_frame with the Relocalizer's covariance: what AMCL / nav2,
//                      Cartographer and the NDT localizers take as their initial pose
//   ~guesses           geometry_msgs/PoseArray, every guess best first, for RViz
//   /diagnostics       diagnostic_msgs/DiagnosticArray: the last relocalization's outcome
// The LiDAR stage is the robot's own localizer, which converges from /initialpose: the
// node does not read the scan. Parameters: node_parameters.hpp.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <topic_tools/shape_shifter.h>

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ros/node/node_parameters.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/sensor_files.hpp"

namespace vireloc::ros1 {

class RelocalizationNode {
 public:
  // Loads the vocabulary and the map, subscribes and advertises. Errors name the file or
  // the parameter.
  static Result<std::unique_ptr<RelocalizationNode>> Create(ros::NodeHandle node,
                                                            ros::NodeHandle private_node,
                                                            const NodeParameters& parameters);

 private:
  struct BufferedImage {
    ros::Time stamp;
    std::string frame_id;
    Image image;
    std::optional<std::vector<Detection>> detections;
  };
  // Detections that came before their image (each topic is its own connection, so a
  // detector's boxes may overtake the image), with the time they came.
  struct EarlyDetections {
    ros::Time received;
    std::vector<Detection> detections;
  };
  struct Camera {
    std::optional<CameraIntrinsics> intrinsics;
    std::deque<BufferedImage> images;  // oldest first
    std::deque<EarlyDetections> early;
    bool has_detections_topic = false;
  };

  RelocalizationNode(ros::NodeHandle node, ros::NodeHandle private_node, NodeParameters parameters,
                     Relocalizer relocalizer);
  void Subscribe();

  void OnImage(std::size_t camera, const sensor_msgs::ImageConstPtr& msg);
  void OnCameraInfo(std::size_t camera, const sensor_msgs::CameraInfoConstPtr& msg);
  void OnDetections(std::size_t camera, const std_msgs::StringConstPtr& msg);
  void OnLost(const topic_tools::ShapeShifter::ConstPtr& msg);
  static void Attach(std::vector<Detection> detections, BufferedImage* image);
  bool OnRelocalize(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void OnTimer(const ros::TimerEvent& event);

  // Relocalizes at `moment` once every camera has an image near it (with its detections
  // where a topic gives them); until then it waits.
  void TryPending();
  // Each camera's image nearest `moment`, or nullptr for a camera that has none within
  // ~max_image_dt (or whose detections have not come yet).
  std::vector<const BufferedImage*> ImagesAt(const ros::Time& moment) const;
  // Runs the Relocalizer on `images` and publishes; the outcome in words.
  Result<std::string> Relocalize(const std::vector<const BufferedImage*>& images);
  void PublishDiagnostics(std::uint8_t level, const std::string& message);

  ros::NodeHandle node_, private_node_;
  NodeParameters parameters_;
  Relocalizer relocalizer_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  std::vector<Camera> cameras_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher initial_pose_, guesses_, diagnostics_;
  ros::ServiceServer service_;
  ros::Timer timer_;
  std::optional<ros::Time> pending_;  // a lost message's time, until its images come
  std::uint8_t last_level_ = diagnostic_msgs::DiagnosticStatus::OK;
  std::string last_message_ = "waiting: no relocalization asked for yet";
};

}  // namespace vireloc::ros1
