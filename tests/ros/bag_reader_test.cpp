// Reading bags for the SDK (ros/bag/bag_reader.hpp), on small bags written here with
// rosbag itself: frames, interpolated poses, mountings from tf, queries at a trigger
// topic, and an error naming the topic, frame or time for each broken bag.
#include "ros/bag/bag_reader.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "ros/messages/ros_messages.hpp"

namespace vireloc::ros1 {
namespace {

constexpr double kStart = 1000.0;

geometry_msgs::TransformStamped Stamped(const Pose& X, const std::string& parent,
                                        const std::string& child, double t) {
  geometry_msgs::TransformStamped s;
  s.header.stamp = ros::Time(t);
  s.header.frame_id = parent;
  s.child_frame_id = child;
  s.transform = ToTransformMsg(X);
  return s;
}

Pose CameraMount() {
  Pose X_BC = Pose::Identity();
  X_BC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical axis along the base's x
  X_BC.translation() = Eigen::Vector3d(0.2, 0, 0.5);
  return X_BC;
}

// What a bag holds; each part can be left out or broken by a test.
struct BagSpec {
  int images = 5;            // at kStart + i, i = 0 .. images - 1, on /cam/image_raw
  double pose_step_s = 0.5;  // odom -> base_link every this many seconds, kStart .. kStart + 3
  bool tf_static = true;     // base_link -> cam_optical
  bool camera_info = true;
  bool detections = true;  // /cam/detections at each image's stamp
  bool lost = true;        // /vireloc/lost at kStart + 4
  bool pose_topic = true;  // /slam_pose (PoseStamped in map) with the odom samples
  bool compressed = false;  // images as PNG on /cam/image_raw/compressed instead
};

// The base drives along x at 1 m/s from x = 0 at kStart.
Pose BaseAt(double t) { return PlanarPose(t - kStart, 0, 0); }

std::string WriteBag(const std::string& name, const BagSpec& spec) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("vireloc_bag_reader_" + name + ".bag")).string();
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  if (spec.tf_static) {
    tf2_msgs::TFMessage mounts;
    mounts.transforms.push_back(Stamped(CameraMount(), "base_link", "cam_optical", kStart));
    bag.write("/tf_static", ros::Time(kStart), mounts);
  }
  for (double t = kStart; t <= kStart + 3 + 1e-9; t += spec.pose_step_s) {
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(Stamped(Pose::Identity(), "map", "odom", t));
    tf.transforms.push_back(Stamped(BaseAt(t), "odom", "base_link", t));
    bag.write("/tf", ros::Time(t), tf);
    if (spec.pose_topic) {
      geometry_msgs::PoseStamped pose;
      pose.header.stamp = ros::Time(t);
      pose.header.frame_id = "map";
      pose.pose = ToPoseMsg(BaseAt(t));
      bag.write("/slam_pose", ros::Time(t), pose);
    }
  }
  CameraIntrinsics k;
  k.width_px = 8;
  k.height_px = 6;
  k.fx_px = k.fy_px = 10;
  k.cx_px = 4;
  k.cy_px = 3;
  for (int i = 0; i < spec.images; ++i) {
    const ros::Time stamp(kStart + i);
    Image image{8, 6, PixelFormat::kGray8,
                std::vector<std::uint8_t>(48, static_cast<std::uint8_t>(i))};
    sensor_msgs::Image msg = ToImageMsg(image.view());
    msg.header.stamp = stamp;
    msg.header.frame_id = "cam_optical";
    if (spec.compressed) {
      sensor_msgs::CompressedImage png;
      png.header = msg.header;
      png.format = "mono8; png compressed";
      cv::imencode(".png", cv::Mat(6, 8, CV_8UC1, image.pixels.data()), png.data);
      bag.write("/cam/image_raw/compressed", stamp, png);
    } else {
      bag.write("/cam/image_raw", stamp, msg);
    }
    if (spec.camera_info) {
      sensor_msgs::CameraInfo info = ToCameraInfoMsg(k);
      info.header = msg.header;
      bag.write("/cam/camera_info", stamp, info);
    }
    if (spec.detections) {
      std_msgs::String detections;
      detections.data = "[{\"label\": \"chair\", \"box\": [1, 1, 3, 4]}]";
      bag.write("/cam/detections", stamp, detections);
    }
  }
  if (spec.lost) {
    std_msgs::Int32 lost;
    lost.data = 0;
    bag.write("/vireloc/lost", ros::Time(kStart + 4), lost);
  }
  bag.close();
  return path;
}

BagMappingOptions MappingOptions(const std::string& detections = "/cam/detections") {
  BagMappingOptions options;
  options.cameras.push_back({"/cam/image_raw", "", detections});
  return options;
}

Result<BagReadSummary> ReadFrames(const std::string& path, const BagMappingOptions& options,
                                  std::vector<BagFrame>* frames) {
  return ReadMappingBag(path, options, nullptr, [&](const BagFrame& frame) {
    frames->push_back(frame);
    return Status::Ok();
  });
}

}  // namespace

TEST_CASE("bag reader: mapping frames get the tf pose, the mounting and the detections", "[ros]") {
  const std::string path = WriteBag("frames", {});
  std::vector<BagFrame> frames;
  std::vector<BagCamera> cameras;
  auto read = ReadMappingBag(
      path, MappingOptions(),
      [&](const std::vector<BagCamera>& described) {
        cameras = described;
        return Status::Ok();
      },
      [&](const BagFrame& frame) {
        frames.push_back(frame);
        return Status::Ok();
      });
  REQUIRE(read.ok());
  REQUIRE(cameras.size() == 1);
  CHECK(cameras[0].frame_id == "cam_optical");
  CHECK(cameras[0].X_BC.isApprox(CameraMount(), 1e-12));
  CHECK(cameras[0].intrinsics.fx_px == 10);
  // Images at +0 .. +4 s, poses over +0 .. +3 s: the last image has no pose.
  CHECK(read->images == 5);
  CHECK(read->frames == 4);
  CHECK(read->images_without_pose == 1);
  REQUIRE(frames.size() == 4);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    CHECK(frames[i].time_s == Approx(kStart + i));
    CHECK(frames[i].X_WB.translation().x() == Approx(static_cast<double>(i)).margin(1e-9));
    REQUIRE(frames[i].images.size() == 1);
    CHECK(frames[i].images[0].image.pixels[0] == i);
    REQUIRE(frames[i].images[0].detections_json);
    CHECK(frames[i].images[0].detections_json->find("chair") != std::string::npos);
  }
}

TEST_CASE("bag reader: compressed images decode, their camera_info one level up", "[ros]") {
  BagSpec spec;
  spec.compressed = true;
  BagMappingOptions options;
  options.cameras.push_back({"/cam/image_raw/compressed", "", ""});
  std::vector<BagFrame> frames;
  auto read = ReadFrames(WriteBag("compressed", spec), options, &frames);
  REQUIRE(read.ok());
  REQUIRE(frames.size() == 4);
  CHECK(frames[2].images[0].image.format == PixelFormat::kGray8);
  CHECK(frames[2].images[0].image.width_px == 8);
  CHECK(frames[2].images[0].image.pixels[0] == 2);
}

TEST_CASE("bag reader: the pose between two samples is interpolated", "[ros]") {
  BagSpec spec;
  spec.pose_step_s = 0.4;  // samples at +0, 0.4, 0.8, 1.2: the image at +1 lies between
  const std::string path = WriteBag("interpolated", spec);
  std::vector<BagFrame> frames;
  REQUIRE(ReadFrames(path, MappingOptions(), &frames).ok());
  REQUIRE(frames.size() >= 2);
  CHECK(frames[1].X_WB.translation().x() == Approx(1.0).margin(1e-6));
}

TEST_CASE("bag reader: a pose topic instead of tf", "[ros]") {
  BagMappingOptions options = MappingOptions();
  options.pose_topic = "/slam_pose";
  std::vector<BagFrame> frames;
  auto read = ReadFrames(WriteBag("pose_topic", {}), options, &frames);
  REQUIRE(read.ok());
  REQUIRE(frames.size() == 4);
  CHECK(frames[3].X_WB.translation().x() == Approx(3.0).margin(1e-9));
  options.pose_topic = "/cam/camera_info";
  read = ReadFrames(WriteBag("pose_topic", {}), options, &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find("pose topic /cam/camera_info is sensor_msgs/CameraInfo, expected "
                            "nav_msgs/Odometry or geometry_msgs/PoseStamped") != std::string::npos);
}

TEST_CASE("bag reader: a gap in the poses longer than the limit names the time", "[ros]") {
  BagSpec spec;
  spec.pose_step_s = 1.5;  // samples at +0, +1.5, +3
  const std::string path = WriteBag("gap", spec);
  std::vector<BagFrame> frames;
  auto read = ReadFrames(path, MappingOptions(), &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find("no pose for the images at 1001.000000 s: the pose samples at "
                            "1000.000000 s and 1001.500000 s are 1.500000 s apart") !=
        std::string::npos);
  BagMappingOptions tolerant = MappingOptions();
  tolerant.max_pose_gap_s = 2;
  frames.clear();
  CHECK(ReadFrames(path, tolerant, &frames).ok());
  CHECK(frames.size() == 4);
}

TEST_CASE("bag reader: each missing part is named", "[ros]") {
  std::vector<BagFrame> frames;
  BagSpec no_info;
  no_info.camera_info = false;
  auto read = ReadFrames(WriteBag("no_info", no_info), MappingOptions(), &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find("camera_info topic /cam/camera_info is not in the bag (topics: ") !=
        std::string::npos);

  BagSpec no_mount;
  no_mount.tf_static = false;
  read = ReadFrames(WriteBag("no_mount", no_mount), MappingOptions(), &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find("no tf from base_link to the camera frame cam_optical of "
                            "/cam/image_raw") != std::string::npos);

  BagMappingOptions other_base = MappingOptions();
  other_base.base_frame = "base_footprint";
  read = ReadFrames(WriteBag("frames", {}), other_base, &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find("no transform to base_footprint on /tf") != std::string::npos);

  BagMappingOptions wrong_type = MappingOptions("/vireloc/lost");
  read = ReadFrames(WriteBag("frames", {}), wrong_type, &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find("detections topic /vireloc/lost is std_msgs/Int32, expected "
                            "std_msgs/String") != std::string::npos);
}

TEST_CASE("bag reader: a truncated bag and a file that is no bag are refused", "[ros]") {
  const std::string path = WriteBag("whole", {});
  const auto size = std::filesystem::file_size(path);
  const std::string truncated = path + ".truncated.bag";
  {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes(size / 2);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(truncated, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  std::vector<BagFrame> frames;
  auto read = ReadFrames(truncated, MappingOptions(), &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find(truncated + ": not a readable ROS bag") == 0);
  const std::string text = path + ".txt";
  std::ofstream(text) << "not a bag\n";
  read = ReadFrames(text, MappingOptions(), &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find(text + ": not a readable ROS bag") == 0);
  read = ReadFrames(path + ".missing", MappingOptions(), &frames);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message() == path + ".missing: no such bag file");
  CHECK(frames.empty());
}

TEST_CASE("bag reader: queries at the trigger topic take each camera's nearest image", "[ros]") {
  BagQueryOptions options;
  options.cameras.push_back({"/cam/image_raw", "", ""});
  std::vector<BagFrame> queries;
  const auto Collect = [&](const BagFrame& query) {
    queries.push_back(query);
    return Status::Ok();
  };
  auto read = ReadQueryBag(WriteBag("frames", {}), options, nullptr, Collect);
  REQUIRE(read.ok());
  REQUIRE(queries.size() == 1);
  CHECK(queries[0].time_s == Approx(kStart + 4));
  REQUIRE(queries[0].images.size() == 1);
  CHECK(queries[0].images[0].image.pixels[0] == 4);  // the image at +4 s
  CHECK_FALSE(queries[0].images[0].detections_json);

  BagSpec early;
  early.images = 3;  // the last image at +2 s, 2 s before the trigger
  queries.clear();
  read = ReadQueryBag(WriteBag("early", early), options, nullptr, Collect);
  REQUIRE(read.ok());
  CHECK(queries.empty());
  CHECK(read->triggers_without_images == 1);

  options.trigger_topic = "/lost";
  read = ReadQueryBag(WriteBag("frames", {}), options, nullptr, Collect);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message().find("trigger topic /lost is not in the bag") != std::string::npos);
}

TEST_CASE("bag reader: an error from the callback stops the reading", "[ros]") {
  int calls = 0;
  auto read =
      ReadMappingBag(WriteBag("frames", {}), MappingOptions(), nullptr, [&](const BagFrame&) {
        ++calls;
        return Status::Error("mapper: full");
      });
  REQUIRE_FALSE(read.ok());
  CHECK(read.message() == "mapper: full");
  CHECK(calls == 1);
}

TEST_CASE("bag reader: the camera_info sibling of an image topic", "[ros]") {
  CHECK(SiblingCameraInfoTopic("/cam/image_raw") == "/cam/camera_info");
  CHECK(SiblingCameraInfoTopic("/a/b/image_rect") == "/a/b/camera_info");
  CHECK(SiblingCameraInfoTopic("image") == "camera_info");
  CHECK(SiblingCameraInfoTopic("/cam/image_raw/compressed") == "/cam/camera_info");
}

}  // namespace vireloc::ros1
