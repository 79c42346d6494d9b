#include "ros/node/relocalization_node.hpp"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>

#include <cmath>
#include <cstdio>

#include "ros/bag/bag_reader.hpp"
#include "ros/messages/ros_messages.hpp"
#include "vireloc/detections_json.hpp"
#include "vireloc/units.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::ros1 {
namespace {

// Images kept per camera: a few seconds at camera rates, enough to answer a request
// whose images arrived before it.
constexpr std::size_t kImagesKept = 10;
constexpr const char* kDiagnosticName = "vireloc_node: relocalization";

geometry_msgs::PoseWithCovarianceStamped InitialPose(const PoseGuess& guess,
                                                     const std::string& frame,
                                                     const ros::Time& stamp) {
  geometry_msgs::PoseWithCovarianceStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.pose.pose = ToPoseMsg(guess.X_WB);
  // Both are (x, y, z, roll, pitch, yaw), row-major.
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) msg.pose.covariance[6 * r + c] = guess.covariance(r, c);
  }
  return msg;
}

}  // namespace

Result<std::unique_ptr<RelocalizationNode>> RelocalizationNode::Create(
    ros::NodeHandle node, ros::NodeHandle private_node, const NodeParameters& parameters) {
  auto vocabulary_file = parameters.vocabulary_path.empty()
                             ? DefaultVocabularyFile()
                             : Result<std::string>(parameters.vocabulary_path);
  if (!vocabulary_file.ok()) return vocabulary_file.status();
  auto vocabulary = Vocabulary::Load(*vocabulary_file);
  if (!vocabulary.ok()) return Status::Error(*vocabulary_file + ": " + vocabulary.message());
  RelocalizerOptions options;
  options.top_k = options.points.top_k = parameters.top_k;
  options.use_objects = !parameters.detections_topics.empty();
  options.objects.objects_on_floor = options.objects.planar_base = parameters.upright_objects;
  auto relocalizer = Relocalizer::Load(options, parameters.map_path,
                                       std::make_shared<const Vocabulary>(std::move(*vocabulary)));
  if (!relocalizer.ok()) return relocalizer.status();
  std::unique_ptr<RelocalizationNode> created(
      new RelocalizationNode(node, private_node, parameters, std::move(*relocalizer)));
  created->Subscribe();
  return created;
}

RelocalizationNode::RelocalizationNode(ros::NodeHandle node, ros::NodeHandle private_node,
                                       NodeParameters parameters, Relocalizer relocalizer)
    : node_(node),
      private_node_(private_node),
      parameters_(std::move(parameters)),
      relocalizer_(std::move(relocalizer)),
      tf_listener_(tf_),
      cameras_(parameters_.camera_topics.size()) {}

void RelocalizationNode::Subscribe() {
  const NodeParameters& p = parameters_;
  for (std::size_t c = 0; c < p.camera_topics.size(); ++c) {
    const std::string info = p.camera_info_topics.empty() || p.camera_info_topics[c].empty()
                                 ? SiblingCameraInfoTopic(p.camera_topics[c])
                                 : p.camera_info_topics[c];
    subscribers_.push_back(node_.subscribe<sensor_msgs::Image>(
        p.camera_topics[c], 5,
        [this, c](const sensor_msgs::ImageConstPtr& msg) { OnImage(c, msg); }));
    subscribers_.push_back(node_.subscribe<sensor_msgs::CameraInfo>(
        info, 5, [this, c](const sensor_msgs::CameraInfoConstPtr& msg) { OnCameraInfo(c, msg); }));
    if (!p.detections_topics.empty() && !p.detections_topics[c].empty()) {
      cameras_[c].has_detections_topic = true;
      subscribers_.push_back(node_.subscribe<std_msgs::String>(
          p.detections_topics[c], 5,
          [this, c](const std_msgs::StringConstPtr& msg) { OnDetections(c, msg); }));
    }
  }
  subscribers_.push_back(node_.subscribe<topic_tools::ShapeShifter>(
      p.lost_topic, 5, [this](const topic_tools::ShapeShifter::ConstPtr& msg) { OnLost(msg); }));
  initial_pose_ = node_.advertise<geometry_msgs::PoseWithCovarianceStamped>("/initialpose", 1);
  guesses_ = private_node_.advertise<geometry_msgs::PoseArray>("guesses", 1);
  diagnostics_ = node_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 5);
  service_ = private_node_.advertiseService("relocalize", &RelocalizationNode::OnRelocalize, this);
  timer_ = node_.createTimer(ros::Duration(1.0), &RelocalizationNode::OnTimer, this);
}

void RelocalizationNode::OnImage(std::size_t camera, const sensor_msgs::ImageConstPtr& msg) {
  const std::string where =
      parameters_.camera_topics[camera] + " at " + std::to_string(msg->header.stamp.toSec()) + " s";
  auto image = FromImageMsg(*msg, where);
  if (!image.ok()) {
    ROS_WARN_THROTTLE(5, "%s", image.message().c_str());
    return;
  }
  Camera& c = cameras_[camera];
  c.images.push_back({msg->header.stamp, msg->header.frame_id, std::move(*image), std::nullopt});
  if (c.images.size() > kImagesKept) c.images.pop_front();
  // Boxes that overtook this image.
  for (auto early = c.early.begin(); early != c.early.end(); ++early) {
    if (std::abs((early->received - msg->header.stamp).toSec()) <= parameters_.max_image_dt_s) {
      Attach(std::move(early->detections), &c.images.back());
      c.early.erase(early);
      break;
    }
  }
  TryPending();
}

void RelocalizationNode::OnCameraInfo(std::size_t camera,
                                      const sensor_msgs::CameraInfoConstPtr& msg) {
  auto intrinsics = FromCameraInfoMsg(*msg, parameters_.camera_topics[camera] + " camera_info");
  if (!intrinsics.ok()) {
    ROS_WARN_THROTTLE(5, "%s", intrinsics.message().c_str());
    return;
  }
  cameras_[camera].intrinsics = *intrinsics;
}

// A detector's boxes carry no stamp (std_msgs/String): they belong to the camera's image
// nearest the time they come, within ~max_image_dt, or wait for it.
void RelocalizationNode::OnDetections(std::size_t camera, const std_msgs::StringConstPtr& msg) {
  const ros::Time received = ros::Time::now();
  const std::string where =
      parameters_.detections_topics[camera] + " at " + std::to_string(received.toSec()) + " s";
  auto detections = ParseDetectionsJson(msg->data, where, static_cast<int>(camera));
  if (!detections.ok()) {
    ROS_WARN_THROTTLE(5, "%s", detections.message().c_str());
    return;
  }
  Camera& c = cameras_[camera];
  BufferedImage* nearest = nullptr;
  double nearest_dt = parameters_.max_image_dt_s;
  for (BufferedImage& image : c.images) {
    const double dt = std::abs((image.stamp - received).toSec());
    if (!image.detections && dt <= nearest_dt) nearest = &image, nearest_dt = dt;
  }
  if (!nearest) {
    c.early.push_back({received, std::move(*detections)});
    if (c.early.size() > kImagesKept) c.early.pop_front();
    return;
  }
  Attach(std::move(*detections), nearest);
  TryPending();
}

void RelocalizationNode::Attach(std::vector<Detection> detections, BufferedImage* image) {
  for (Detection& detection : detections) detection.timestamp_s = image->stamp.toSec();
  image->detections = std::move(detections);
}

void RelocalizationNode::OnLost(const topic_tools::ShapeShifter::ConstPtr&) {
  pending_ = ros::Time::now();
  ROS_INFO("lost at %.3f s: relocalizing with the next images", pending_->toSec());
  TryPending();
}

bool RelocalizationNode::OnRelocalize(std_srvs::Trigger::Request&,
                                      std_srvs::Trigger::Response& response) {
  // The newest image of the first camera sets the moment; the others' nearest go with it.
  if (cameras_[0].images.empty()) {
    response.success = false;
    response.message = "no image yet on " + parameters_.camera_topics[0];
    return true;
  }
  const std::vector<const BufferedImage*> images = ImagesAt(cameras_[0].images.back().stamp);
  auto outcome = Relocalize(images);
  response.success = outcome.ok();
  response.message = outcome.ok() ? *outcome : outcome.message();
  return true;
}

void RelocalizationNode::OnTimer(const ros::TimerEvent&) {
  if (pending_ && (ros::Time::now() - *pending_).toSec() > parameters_.lost_timeout_s) {
    const std::string message = "lost at " + std::to_string(pending_->toSec()) +
                                " s, but no images of every camera came within " +
                                std::to_string(parameters_.lost_timeout_s) + " s";
    ROS_WARN("%s", message.c_str());
    pending_.reset();
    PublishDiagnostics(diagnostic_msgs::DiagnosticStatus::ERROR, message);
    return;
  }
  PublishDiagnostics(last_level_, last_message_);
}

void RelocalizationNode::TryPending() {
  if (!pending_) return;
  const std::vector<const BufferedImage*> images = ImagesAt(*pending_);
  for (const BufferedImage* image : images) {
    if (!image) return;
  }
  pending_.reset();
  auto outcome = Relocalize(images);
  if (!outcome.ok()) ROS_WARN("%s", outcome.message().c_str());
}

std::vector<const RelocalizationNode::BufferedImage*> RelocalizationNode::ImagesAt(
    const ros::Time& moment) const {
  std::vector<const BufferedImage*> chosen;
  for (const Camera& camera : cameras_) {
    const BufferedImage* best = nullptr;
    double best_dt = parameters_.max_image_dt_s;
    for (const BufferedImage& image : camera.images) {
      const double dt = std::abs((image.stamp - moment).toSec());
      if (dt <= best_dt && (!camera.has_detections_topic || image.detections)) {
        best = &image;
        best_dt = dt;
      }
    }
    chosen.push_back(best);
  }
  return chosen;
}

Result<std::string> RelocalizationNode::Relocalize(
    const std::vector<const BufferedImage*>& images) {
  RelocalizationQuery query;
  for (std::size_t c = 0; c < images.size(); ++c) {
    const std::string& topic = parameters_.camera_topics[c];
    if (!images[c]) return Status::Error(topic + ": no image near the moment asked for");
    if (!cameras_[c].intrinsics) return Status::Error(topic + ": no CameraInfo yet");
    CameraImage view;
    view.camera.camera_id = static_cast<int>(c);
    view.camera.name = topic;
    view.camera.intrinsics = *cameras_[c].intrinsics;
    try {
      auto X_BC = FromTransformMsg(
          tf_.lookupTransform(parameters_.base_frame, images[c]->frame_id, ros::Time(0)).transform,
          "tf " + parameters_.base_frame + " -> " + images[c]->frame_id);
      if (!X_BC.ok()) return X_BC.status();
      view.camera.X_BC = *X_BC;
    } catch (const tf2::TransformException& error) {
      return Status::Error(topic + ": no tf from " + parameters_.base_frame + " to " +
                           images[c]->frame_id + ": " + error.what());
    }
    view.image = images[c]->image.view();
    view.detections = images[c]->detections;
    query.cameras.push_back(std::move(view));
  }
  const ros::Time stamp = images[0]->stamp;
  query.timestamp_s = stamp.toSec();
  auto result = relocalizer_.Relocalize(query);
  if (!result.ok()) return result.status();
  geometry_msgs::PoseArray all;
  all.header.stamp = stamp;
  all.header.frame_id = parameters_.map_frame;
  for (const PoseGuess& guess : result->guesses) all.poses.push_back(ToPoseMsg(guess.X_WB));
  guesses_.publish(all);
  if (result->status != RelocalizationStatus::kFound) {
    PublishDiagnostics(diagnostic_msgs::DiagnosticStatus::WARN, "not found: " + result->reason);
    return "not found: " + result->reason;
  }
  const PoseGuess& best = result->guesses.front();
  char text[200];
  std::snprintf(text, sizeof(text),
                "at %.3f s: %zu guesses, best (%s) x %.2f y %.2f yaw %.1f deg, credibility %.2f",
                stamp.toSec(), result->guesses.size(), ToString(best.source),
                best.X_WB.translation().x(), best.X_WB.translation().y(),
                RadToDeg(YawOf(best.X_WB)), best.credibility);
  if (best.credibility < parameters_.min_credibility) {
    PublishDiagnostics(diagnostic_msgs::DiagnosticStatus::WARN,
                       std::string(text) + ": below ~min_credibility, no /initialpose");
    return std::string(text) + ": below ~min_credibility, no /initialpose";
  }
  initial_pose_.publish(InitialPose(best, parameters_.map_frame, stamp));
  PublishDiagnostics(diagnostic_msgs::DiagnosticStatus::OK, text);
  ROS_INFO("%s", text);
  return std::string(text);
}

void RelocalizationNode::PublishDiagnostics(std::uint8_t level, const std::string& message) {
  last_level_ = level;
  last_message_ = message;
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  diagnostic_msgs::DiagnosticStatus status;
  status.level = level;
  status.name = kDiagnosticName;
  status.message = message;
  status.hardware_id = parameters_.map_path;
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    diagnostic_msgs::KeyValue images;
    images.key = parameters_.camera_topics[c];
    images.value = std::to_string(cameras_[c].images.size()) + " images buffered" +
                   (cameras_[c].intrinsics ? "" : ", no CameraInfo yet");
    status.values.push_back(images);
  }
  array.status.push_back(status);
  diagnostics_.publish(array);
}

}  // namespace vireloc::ros1
