#include "ros/bag/bag_reader.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "ros/bag/bag_structure.hpp"
#include "ros/bag/message_layout.hpp"
#include "ros/messages/ros_messages.hpp"

namespace vireloc::ros1 {
namespace {

constexpr const char* kImage = "sensor_msgs/Image";
constexpr const char* kCompressedImage = "sensor_msgs/CompressedImage";
constexpr const char* kCameraInfo = "sensor_msgs/CameraInfo";
constexpr const char* kString = "std_msgs/String";
constexpr const char* kTf = "tf2_msgs/TFMessage";
constexpr const char* kOdometry = "nav_msgs/Odometry";
constexpr const char* kPoseStamped = "geometry_msgs/PoseStamped";

std::string Seconds(double t) { return std::to_string(t) + " s"; }

Status CheckCameraOptions(const std::vector<BagCameraTopics>& cameras) {
  if (cameras.empty()) return Status::Error("no camera topic");
  for (const BagCameraTopics& camera : cameras) {
    if (camera.image_topic.empty()) return Status::Error("a camera has no image topic");
  }
  return Status::Ok();
}

std::string InfoTopic(const BagCameraTopics& camera) {
  return camera.info_topic.empty() ? SiblingCameraInfoTopic(camera.image_topic) : camera.info_topic;
}

// The layout of each message type the reader takes (only these: another does not compile).
template <typename T>
MessageLayout LayoutOf();
template <>
MessageLayout LayoutOf<sensor_msgs::Image>() {
  return MessageLayout::kImage;
}
template <>
MessageLayout LayoutOf<sensor_msgs::CompressedImage>() {
  return MessageLayout::kCompressedImage;
}
template <>
MessageLayout LayoutOf<sensor_msgs::CameraInfo>() {
  return MessageLayout::kCameraInfo;
}
template <>
MessageLayout LayoutOf<tf2_msgs::TFMessage>() {
  return MessageLayout::kTfMessage;
}
template <>
MessageLayout LayoutOf<std_msgs::String>() {
  return MessageLayout::kString;
}
template <>
MessageLayout LayoutOf<geometry_msgs::PoseStamped>() {
  return MessageLayout::kPoseStamped;
}
template <>
MessageLayout LayoutOf<nav_msgs::Odometry>() {
  return MessageLayout::kOdometry;
}

// A message's serialized bytes, checked against its layout (roscpp sizes arrays from
// lengths it has not checked: message_layout.hpp). The buffer is reused from message to
// message (images are large and alike): valid until the next call.
template <typename T>
Result<const std::vector<std::uint8_t>*> CheckedBytes(const rosbag::MessageInstance& m) {
  thread_local std::vector<std::uint8_t> bytes;
  bytes.resize(m.size());
  ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(stream);
  if (Status s = CheckMessageLayout(bytes.data(), bytes.size(), LayoutOf<T>()); !s.ok()) {
    return Status::Error("a message on " + m.getTopic() + " at " + Seconds(m.getTime().toSec()) +
                         " (" + ros::message_traits::datatype<T>() + "): " + s.message());
  }
  return &bytes;
}

// A message as T, or an error naming it: its bytes checked first, and rosbag hands over
// null when the message's type or checksum is not T's (a damaged connection record).
template <typename T>
Result<boost::shared_ptr<T>> As(const rosbag::MessageInstance& m) {
  if (auto bytes = CheckedBytes<T>(m); !bytes.ok()) return bytes.status();
  boost::shared_ptr<T> message = m.instantiate<T>();
  if (!message) {
    return Status::Error("a message on " + m.getTopic() + " at " + Seconds(m.getTime().toSec()) +
                         " is not a valid " + ros::message_traits::datatype<T>());
  }
  return message;
}

// An image message's header stamp, read from its checked bytes without deserializing the
// pixels (both image types start with std_msgs/Header: seq, then stamp secs and nsecs).
template <typename T>
Result<double> StampOf(const rosbag::MessageInstance& m) {
  auto bytes = CheckedBytes<T>(m);
  if (!bytes.ok()) return bytes.status();
  std::uint32_t secs = 0, nsecs = 0;
  std::memcpy(&secs, (*bytes)->data() + 4, 4);
  std::memcpy(&nsecs, (*bytes)->data() + 8, 4);
  return ros::Time(secs, nsecs).toSec();
}

Result<double> ImageStamp(const rosbag::MessageInstance& m) {
  return m.getDataType() == kImage ? StampOf<sensor_msgs::Image>(m)
                                   : StampOf<sensor_msgs::CompressedImage>(m);
}

// A camera topic's message, raw or compressed.
struct ImageMessage {
  boost::shared_ptr<sensor_msgs::Image> raw;
  boost::shared_ptr<sensor_msgs::CompressedImage> compressed;
  const std_msgs::Header& header() const { return raw ? raw->header : compressed->header; }
};

Result<ImageMessage> ImageOf(const rosbag::MessageInstance& m) {
  ImageMessage image;
  if (m.getDataType() == kImage) {
    auto raw = As<sensor_msgs::Image>(m);
    if (!raw.ok()) return raw.status();
    image.raw = *raw;
  } else {
    auto compressed = As<sensor_msgs::CompressedImage>(m);
    if (!compressed.ok()) return compressed.status();
    image.compressed = *compressed;
  }
  return image;
}

// What both readers need: the bag, its topics' types, the tf tree, the cameras (their
// CameraInfo and mounting) and their detections.
class BagSource {
 public:
  BagSource(std::string path, std::vector<BagCameraTopics> cameras, std::string base_frame)
      : path_(std::move(path)), topics_(std::move(cameras)), base_frame_(std::move(base_frame)) {}

  Status Error(const std::string& what) const { return Status::Error(path_ + ": " + what); }
  rosbag::Bag& bag() { return bag_; }
  tf2::BufferCore& tf() { return *tf_; }

  Status Open() {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path_, error)) return Error("no such bag file");
    if (Status s = CheckBagStructure(path_); !s.ok())
      return Error("not a readable ROS bag (truncated or damaged?): " + s.message());
    bag_.open(path_, rosbag::bagmode::Read);
    rosbag::View all(bag_);
    for (const rosbag::ConnectionInfo* connection : all.getConnections())
      types_[connection->topic] = connection->datatype;
    if (all.size() == 0) return Error("the bag holds no messages");
    // tf2 drops what is older than its cache time behind the newest sample: keep it all.
    const double span_s = (all.getEndTime() - all.getBeginTime()).toSec();
    tf_ = std::make_unique<tf2::BufferCore>(ros::Duration(std::max(10.0, span_s + 10.0)));
    for (const BagCameraTopics& camera : topics_) {
      if (Status s = RequireTopic(camera.image_topic, {kImage, kCompressedImage}, "image"); !s.ok())
        return s;
      if (Status s = RequireTopic(InfoTopic(camera), {kCameraInfo}, "camera_info"); !s.ok())
        return s;
      if (!camera.detections_topic.empty()) {
        if (Status s = RequireTopic(camera.detections_topic, {kString}, "detections"); !s.ok())
          return s;
      }
    }
    if (!types_.count("/tf") && !types_.count("/tf_static"))
      return Error("no /tf or /tf_static in the bag: cannot place the cameras on the robot");
    return Status::Ok();
  }

  Status RequireTopic(const std::string& topic, std::initializer_list<const char*> allowed,
                      const std::string& role) const {
    auto found = types_.find(topic);
    if (found == types_.end()) {
      std::string present;
      for (const auto& [name, type] : types_) present += (present.empty() ? "" : ", ") + name;
      return Error(role + " topic " + topic + " is not in the bag (topics: " + present + ")");
    }
    if (allowed.size() == 0) return Status::Ok();  // any type
    std::string expected;
    for (const char* type : allowed) {
      if (found->second == type) return Status::Ok();
      expected += (expected.empty() ? "" : " or ") + std::string(type);
    }
    return Error(role + " topic " + topic + " is " + found->second + ", expected " + expected);
  }

  // Every /tf and /tf_static message into the buffer; `on_base` gets the time of each
  // dynamic transform whose child is the base (the SLAM pose's samples).
  Status LoadTf(const std::function<void(double)>& on_base) {
    for (const char* topic : {"/tf", "/tf_static"}) {
      if (!types_.count(topic)) continue;
      if (Status s = RequireTopic(topic, {kTf}, "tf"); !s.ok()) return s;
      const bool is_static = std::string(topic) == "/tf_static";
      for (const rosbag::MessageInstance& m : rosbag::View(bag_, rosbag::TopicQuery(topic))) {
        // Held here: a range-for over a temporary's member would outlive the message.
        const auto message = As<tf2_msgs::TFMessage>(m);
        if (!message.ok()) return Error(message.message());
        for (const geometry_msgs::TransformStamped& t : (*message)->transforms) {
          const std::string where = std::string(topic) + " at " + Seconds(t.header.stamp.toSec()) +
                                    " (" + t.header.frame_id + " -> " + t.child_frame_id + ")";
          if (auto pose = FromTransformMsg(t.transform, where); !pose.ok())
            return Error(pose.message());
          if (!tf_->setTransform(t, "bag", is_static))
            return Error(where + ": tf2 refused the transform");
          if (!is_static && t.child_frame_id == base_frame_ && on_base)
            on_base(t.header.stamp.toSec());
        }
      }
    }
    return Status::Ok();
  }

  // Per camera: the first CameraInfo, the images' frame and its mounting from tf.
  Result<std::vector<BagCamera>> LoadCameras() {
    std::vector<BagCamera> cameras;
    for (const BagCameraTopics& topics : topics_) {
      BagCamera camera;
      const std::string info_topic = InfoTopic(topics);
      rosbag::View infos(bag_, rosbag::TopicQuery(info_topic));
      if (infos.size() == 0) return Error("camera_info topic " + info_topic + " has no messages");
      const auto info = As<sensor_msgs::CameraInfo>(*infos.begin());
      if (!info.ok()) return Error(info.message());
      auto intrinsics = FromCameraInfoMsg(**info, info_topic);
      if (!intrinsics.ok()) return Error(intrinsics.message());
      camera.intrinsics = *intrinsics;
      rosbag::View images(bag_, rosbag::TopicQuery(topics.image_topic));
      if (images.size() == 0)
        return Error("image topic " + topics.image_topic + " has no messages");
      auto first = ImageOf(*images.begin());
      if (!first.ok()) return Error(first.message());
      camera.frame_id = first->header().frame_id;
      if (camera.frame_id.empty())
        return Error("image topic " + topics.image_topic + ": images have no frame_id");
      try {
        const geometry_msgs::TransformStamped X_BC =
            tf_->lookupTransform(base_frame_, camera.frame_id, ros::Time(0));
        auto mounting =
            FromTransformMsg(X_BC.transform, "tf " + base_frame_ + " -> " + camera.frame_id);
        if (!mounting.ok()) return Error(mounting.message());
        camera.X_BC = *mounting;
      } catch (const tf2::TransformException& error) {
        return Error("no tf from " + base_frame_ + " to the camera frame " + camera.frame_id +
                     " of " + topics.image_topic + ": " + error.what());
      }
      cameras.push_back(camera);
    }
    if (Status s = LoadDetections(); !s.ok()) return s;
    return cameras;
  }

  // An image message decoded, with its detections when the camera has a topic for them.
  Result<BagCameraImage> Take(int camera, const rosbag::MessageInstance& m) {
    auto message = ImageOf(m);
    if (!message.ok()) return Error(message.message());
    const std_msgs::Header& header = message->header();
    const std::string where = m.getTopic() + " at " + Seconds(header.stamp.toSec());
    auto image = message->raw ? FromImageMsg(*message->raw, where)
                              : FromCompressedImageMsg(*message->compressed, where);
    if (!image.ok()) return Error(image.message());
    BagCameraImage taken{camera, header.stamp.toSec(), std::move(*image), std::nullopt};
    if (!topics_[camera].detections_topic.empty()) {
      const auto& by_time = detections_[camera];
      auto found = by_time.find(header.stamp.toNSec());
      taken.detections_json = found != by_time.end() ? found->second : "[]";
    }
    return taken;
  }

  std::vector<std::string> ImageTopics() const {
    std::vector<std::string> topics;
    for (const BagCameraTopics& camera : topics_) topics.push_back(camera.image_topic);
    return topics;
  }

  int CameraOf(const std::string& topic) const {
    for (std::size_t c = 0; c < topics_.size(); ++c) {
      if (topics_[c].image_topic == topic) return static_cast<int>(c);
    }
    return -1;
  }

 private:
  // Detections by camera and bag time (nanoseconds): the recorder writes each at its
  // image's stamp.
  Status LoadDetections() {
    detections_.assign(topics_.size(), {});
    for (std::size_t c = 0; c < topics_.size(); ++c) {
      const std::string& topic = topics_[c].detections_topic;
      if (topic.empty()) continue;
      for (const rosbag::MessageInstance& m : rosbag::View(bag_, rosbag::TopicQuery(topic))) {
        const auto detections = As<std_msgs::String>(m);
        if (!detections.ok()) return Error(detections.message());
        detections_[c][m.getTime().toNSec()] = (*detections)->data;
      }
    }
    return Status::Ok();
  }

  std::string path_;
  std::vector<BagCameraTopics> topics_;
  std::string base_frame_;
  rosbag::Bag bag_;
  std::map<std::string, std::string> types_;
  std::unique_ptr<tf2::BufferCore> tf_;
  std::vector<std::map<std::uint64_t, std::string>> detections_;
};

// The mapping frames: images grouped by stamp, each with the SLAM pose at its time.
class MappingReader {
 public:
  MappingReader(const std::string& path, const BagMappingOptions& options)
      : source_(path, options.cameras, options.base_frame), options_(options) {}

  Result<BagReadSummary> Read(const BagCamerasCallback& on_cameras,
                              const BagFrameCallback& on_frame) {
    if (Status s = source_.Open(); !s.ok()) return s;
    if (Status s = LoadPoses(); !s.ok()) return s;
    auto cameras = source_.LoadCameras();
    if (!cameras.ok()) return cameras.status();
    summary_.cameras = *cameras;
    if (on_cameras) {
      if (Status s = on_cameras(summary_.cameras); !s.ok()) return s;
    }
    BagFrame pending;
    std::set<int> pending_cameras;
    for (const rosbag::MessageInstance& m :
         rosbag::View(source_.bag(), rosbag::TopicQuery(source_.ImageTopics()))) {
      const int camera = source_.CameraOf(m.getTopic());
      auto image = source_.Take(camera, m);
      if (!image.ok()) return image.status();
      ++summary_.images;
      if (!pending.images.empty() &&
          (std::abs(image->stamp_s - pending.time_s) > options_.max_camera_skew_s ||
           pending_cameras.count(camera))) {
        if (Status s = Flush(&pending, on_frame); !s.ok()) return s;
        pending_cameras.clear();
      }
      if (pending.images.empty()) pending.time_s = image->stamp_s;
      pending.images.push_back(std::move(*image));
      pending_cameras.insert(camera);
    }
    if (!pending.images.empty()) {
      if (Status s = Flush(&pending, on_frame); !s.ok()) return s;
    }
    return summary_;
  }

 private:
  // The tf tree, and the pose samples' times (of the base's own transform, or of the
  // pose topic) for the gap check.
  Status LoadPoses() {
    const bool from_tf = options_.pose_topic.empty();
    if (Status s = source_.LoadTf([&](double t) {
          if (from_tf) pose_times_.push_back(t);
        });
        !s.ok()) {
      return s;
    }
    if (!from_tf) {
      if (Status s = source_.RequireTopic(options_.pose_topic, {kOdometry, kPoseStamped}, "pose");
          !s.ok()) {
        return s;
      }
      pose_tf_ = std::make_unique<tf2::BufferCore>(source_.tf().getCacheLength());
      for (const rosbag::MessageInstance& m :
           rosbag::View(source_.bag(), rosbag::TopicQuery(options_.pose_topic))) {
        if (Status s = AddPoseMessage(m); !s.ok()) return s;
      }
    }
    std::sort(pose_times_.begin(), pose_times_.end());
    if (pose_times_.empty()) {
      return source_.Error(from_tf
                               ? "no transform to " + options_.base_frame + " on /tf: no SLAM pose"
                               : "pose topic " + options_.pose_topic + " has no messages");
    }
    summary_.first_pose_s = pose_times_.front();
    summary_.last_pose_s = pose_times_.back();
    return Status::Ok();
  }

  Status AddPoseMessage(const rosbag::MessageInstance& m) {
    geometry_msgs::TransformStamped t;
    geometry_msgs::Pose pose;
    if (m.getDataType() == kOdometry) {
      const auto odometry = As<nav_msgs::Odometry>(m);
      if (!odometry.ok()) return source_.Error(odometry.message());
      t.header = (*odometry)->header;
      pose = (*odometry)->pose.pose;
    } else {
      const auto stamped = As<geometry_msgs::PoseStamped>(m);
      if (!stamped.ok()) return source_.Error(stamped.message());
      t.header = (*stamped)->header;
      pose = (*stamped)->pose;
    }
    const std::string where = options_.pose_topic + " at " + Seconds(t.header.stamp.toSec());
    if (t.header.frame_id != options_.map_frame) {
      return source_.Error(where + ": frame_id \"" + t.header.frame_id +
                           "\", expected the map frame \"" + options_.map_frame + "\"");
    }
    auto X_WB = FromPoseMsg(pose, where);
    if (!X_WB.ok()) return source_.Error(X_WB.message());
    t.child_frame_id = options_.base_frame;
    t.transform = ToTransformMsg(*X_WB);
    if (!pose_tf_->setTransform(t, "bag", false))
      return source_.Error(where + ": tf2 refused the pose");
    pose_times_.push_back(t.header.stamp.toSec());
    return Status::Ok();
  }

  // Hands `frame` over with the pose at its time, or counts it as without pose.
  Status Flush(BagFrame* frame, const BagFrameCallback& on_frame) {
    BagFrame out = std::move(*frame);
    *frame = BagFrame{};
    // The cameras in the options' order, as a robot's frame lists them, whatever order
    // the bag interleaved messages of one stamp in.
    std::stable_sort(
        out.images.begin(), out.images.end(),
        [](const BagCameraImage& a, const BagCameraImage& b) { return a.camera < b.camera; });
    const double t = out.time_s;
    if (t < pose_times_.front() || t > pose_times_.back()) {
      summary_.images_without_pose += static_cast<int>(out.images.size());
      return Status::Ok();
    }
    const auto after = std::lower_bound(pose_times_.begin(), pose_times_.end(), t);
    if (*after != t && *after - *(after - 1) > options_.max_pose_gap_s) {
      return source_.Error("no pose for the images at " + Seconds(t) + ": the pose samples at " +
                           Seconds(*(after - 1)) + " and " + Seconds(*after) + " are " +
                           Seconds(*after - *(after - 1)) + " apart (more than " +
                           Seconds(options_.max_pose_gap_s) + ")");
    }
    tf2::BufferCore& poses = pose_tf_ ? *pose_tf_ : source_.tf();
    try {
      const geometry_msgs::TransformStamped X_WB =
          poses.lookupTransform(options_.map_frame, options_.base_frame, ros::Time(t));
      auto pose = FromTransformMsg(X_WB.transform, "pose at " + Seconds(t));
      if (!pose.ok()) return source_.Error(pose.message());
      out.X_WB = *pose;
    } catch (const tf2::TransformException& error) {
      return source_.Error("no pose " + options_.map_frame + " -> " + options_.base_frame + " at " +
                           Seconds(t) + ": " + error.what());
    }
    ++summary_.frames;
    return on_frame ? on_frame(out) : Status::Ok();
  }

  BagSource source_;
  BagMappingOptions options_;
  std::unique_ptr<tf2::BufferCore> pose_tf_;
  std::vector<double> pose_times_;
  BagReadSummary summary_;
};

// The queries: at each trigger message, every camera's nearest image.
class QueryReader {
 public:
  QueryReader(const std::string& path, const BagQueryOptions& options)
      : source_(path, options.cameras, options.base_frame), options_(options) {}

  Result<BagReadSummary> Read(const BagCamerasCallback& on_cameras,
                              const BagFrameCallback& on_query) {
    if (Status s = source_.Open(); !s.ok()) return s;
    if (Status s = source_.RequireTopic(options_.trigger_topic, {}, "trigger"); !s.ok()) return s;
    if (Status s = source_.LoadTf(nullptr); !s.ok()) return s;
    auto cameras = source_.LoadCameras();
    if (!cameras.ok()) return cameras.status();
    summary_.cameras = *cameras;
    if (on_cameras) {
      if (Status s = on_cameras(summary_.cameras); !s.ok()) return s;
    }
    // Each camera's images by stamp; decoded only when a trigger picks them.
    std::vector<std::map<double, rosbag::MessageInstance>> images(options_.cameras.size());
    for (const rosbag::MessageInstance& m :
         rosbag::View(source_.bag(), rosbag::TopicQuery(source_.ImageTopics()))) {
      auto stamp = ImageStamp(m);
      if (!stamp.ok()) return source_.Error(stamp.message());
      images[source_.CameraOf(m.getTopic())].emplace(*stamp, m);
      ++summary_.images;
    }
    for (const rosbag::MessageInstance& trigger :
         rosbag::View(source_.bag(), rosbag::TopicQuery(options_.trigger_topic))) {
      BagFrame query;
      query.time_s = trigger.getTime().toSec();
      for (std::size_t c = 0; c < images.size(); ++c) {
        const rosbag::MessageInstance* nearest = Nearest(images[c], query.time_s);
        if (!nearest) continue;
        auto image = source_.Take(static_cast<int>(c), *nearest);
        if (!image.ok()) return image.status();
        query.images.push_back(std::move(*image));
      }
      if (query.images.size() != images.size()) {
        ++summary_.triggers_without_images;
        continue;
      }
      ++summary_.frames;
      if (on_query) {
        if (Status s = on_query(query); !s.ok()) return s;
      }
    }
    return summary_;
  }

 private:
  const rosbag::MessageInstance* Nearest(const std::map<double, rosbag::MessageInstance>& images,
                                         double t) const {
    const rosbag::MessageInstance* best = nullptr;
    double best_dt = options_.max_image_dt_s;
    auto after = images.lower_bound(t);
    for (auto it : {after, after == images.begin() ? images.end() : std::prev(after)}) {
      if (it == images.end()) continue;
      const double dt = std::abs(it->first - t);
      if (dt <= best_dt) best = &it->second, best_dt = dt;
    }
    return best;
  }

  BagSource source_;
  BagQueryOptions options_;
  BagReadSummary summary_;
};

template <typename Reader, typename Options>
Result<BagReadSummary> ReadBag(const std::string& path, const Options& options,
                               const BagCamerasCallback& on_cameras,
                               const BagFrameCallback& on_frame) {
  if (Status s = CheckCameraOptions(options.cameras); !s.ok())
    return Status::Error(path + ": " + s.message());
  try {
    return Reader(path, options).Read(on_cameras, on_frame);
  } catch (const std::exception& error) {  // rosbag::BagException and its kin
    return Status::Error(path +
                         ": not a readable ROS bag (truncated or damaged?): " + error.what());
  }
}

}  // namespace

std::string SiblingCameraInfoTopic(const std::string& topic) {
  // image_transport's compressed stream lives one level down: /cam/image_raw/compressed.
  const std::string suffix = "/compressed";
  const bool compressed = topic.size() > suffix.size() &&
                          topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) == 0;
  const std::string image_topic =
      compressed ? topic.substr(0, topic.size() - suffix.size()) : topic;
  const std::size_t slash = image_topic.rfind('/');
  return (slash == std::string::npos ? std::string() : image_topic.substr(0, slash + 1)) +
         "camera_info";
}

std::vector<std::string> SplitTopicList(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (!text.empty() && start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    parts.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return parts;
}

Result<BagReadSummary> ReadMappingBag(const std::string& path, const BagMappingOptions& options,
                                      const BagCamerasCallback& on_cameras,
                                      const BagFrameCallback& on_frame) {
  if (!(options.max_pose_gap_s > 0) || !std::isfinite(options.max_pose_gap_s))
    return Status::Error(path + ": the max pose gap must be a positive number of seconds");
  if (!(options.max_camera_skew_s >= 0) || !std::isfinite(options.max_camera_skew_s))
    return Status::Error(path + ": the max camera skew must be a number of seconds >= 0");
  if (options.map_frame.empty() || options.base_frame.empty())
    return Status::Error(path + ": the map and base frames must be named");
  return ReadBag<MappingReader>(path, options, on_cameras, on_frame);
}

Result<BagReadSummary> ReadQueryBag(const std::string& path, const BagQueryOptions& options,
                                    const BagCamerasCallback& on_cameras,
                                    const BagFrameCallback& on_query) {
  if (!(options.max_image_dt_s >= 0) || !std::isfinite(options.max_image_dt_s))
    return Status::Error(path + ": the max image time offset must be a number of seconds >= 0");
  if (options.trigger_topic.empty() || options.base_frame.empty())
    return Status::Error(path + ": the trigger topic and the base frame must be named");
  return ReadBag<QueryReader>(path, options, on_cameras, on_query);
}

}  // namespace vireloc::ros1
