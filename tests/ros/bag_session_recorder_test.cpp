// A run recorded as a ROS bag (ros/record/bag_session_recorder.hpp): every topic the
// header promises, at the times it promises, read back with rosbag; the recording is
// atomic and a failed run leaves nothing.
#include "ros/record/bag_session_recorder.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>

#include "ros/messages/ros_messages.hpp"

namespace vireloc::ros1 {
namespace {

sim::RigConfig TestRig() {
  sim::RigConfig rig;
  sim::CameraMount camera;
  camera.name = "front cam";  // not a ROS name: made one
  camera.X_BC.translation() = Eigen::Vector3d(0.1, 0, 0.4);
  rig.cameras.push_back(camera);
  sim::LidarMount lidar;
  lidar.name = "lidar2d";
  lidar.model = render::LidarModel::Planar(180, 45, 0.1, 30);  // 5 rays
  lidar.X_BL.translation() = Eigen::Vector3d(0, 0, 0.3);
  rig.lidars.push_back(lidar);
  return rig;
}

struct Instant {
  Image image{4, 2, PixelFormat::kRgb8, std::vector<std::uint8_t>(24, 7)};
  std::vector<CameraImage> cameras;
  std::vector<sim::LidarCapture> lidars;
  sim::RecordedInstant recorded;

  Instant(double time_s, int attempt, std::optional<Pose> slam) {
    CameraInfo camera;
    camera.camera_id = 0;
    camera.intrinsics.width_px = 4;
    camera.intrinsics.height_px = 2;
    camera.intrinsics.fx_px = camera.intrinsics.fy_px = 3;
    Detection chair;
    chair.label = "chair";
    chair.box = {0.5, 0.25, 2.5, 1.5};
    chair.confidence = 0.75;
    cameras.push_back({camera, image.view(), std::vector<Detection>{chair}});
    sim::LidarCapture scan;
    scan.lidar_index = 0;
    scan.scan.ring_count = 1;
    scan.scan.azimuth_count = 5;
    scan.scan.ranges_m = {1.0f, std::nanf(""), 2.0f, 3.0f, 4.0f};
    lidars.push_back(scan);
    recorded.time_s = time_s;
    recorded.attempt = attempt;
    recorded.X_MB_slam = slam;
    recorded.X_WB_true = PlanarPose(time_s, 1, 0);
    recorded.X_MB_true = PlanarPose(time_s, 1.1, 0);
    recorded.cameras = &cameras;
    recorded.lidars = &lidars;
  }
};

std::string TempBag(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / ("vireloc_recorder_" + name + ".bag");
  std::filesystem::remove(path);
  return path.string();
}

}  // namespace

TEST_CASE("bag recorder: every promised topic at the promised time", "[ros]") {
  const std::string path = TempBag("topics");
  {
    BagSessionRecorder recorder(path);
    REQUIRE(recorder.Begin(TestRig()).ok());
    for (int i = 0; i < 3; ++i) {
      Instant mapping(0.5 * i, -1, PlanarPose(0.5 * i, 0, 0));
      REQUIRE(recorder.Record(mapping.recorded).ok());
    }
    Instant attempt(2.0, 2, std::nullopt);  // the attempt's own clock: 2 s
    REQUIRE(recorder.Record(attempt.recorded).ok());
    CHECK_FALSE(std::filesystem::exists(path));  // nothing before Finish
    REQUIRE(recorder.Finish().ok());
  }
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::map<std::string, std::vector<double>> times;
  for (const rosbag::MessageInstance& m : rosbag::View(bag))
    times[m.getTopic()].push_back(m.getTime().toSec() - kBagEpochS);
  const std::vector<double> all = {0, 0.5, 1.0, 1.0 + kAttemptGapS + 2.0};
  const std::vector<double> mapping = {0, 0.5, 1.0};
  for (const char* topic :
       {"/front_cam/image_raw", "/front_cam/camera_info", "/front_cam/detections", "/lidar2d/scan",
        "/ground_truth/pose", "/ground_truth/pose_in_map"}) {
    INFO(topic);
    REQUIRE(times[topic].size() == all.size());
    for (std::size_t i = 0; i < all.size(); ++i)
      CHECK(times[topic][i] == Approx(all[i]).margin(1e-6));
  }
  CHECK(times["/tf"].size() == mapping.size());  // no pose while lost
  CHECK(times["/odom"].size() == mapping.size());
  CHECK(times["/tf_static"].size() == 1);
  REQUIRE(times["/vireloc/lost"].size() == 1);
  CHECK(times["/vireloc/lost"][0] == Approx(all.back()).margin(1e-6));

  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    if (m.getTopic() == "/tf_static") {
      const auto mounts = m.instantiate<tf2_msgs::TFMessage>();
      REQUIRE(mounts->transforms.size() == 2);
      CHECK(mounts->transforms[0].child_frame_id == "front_cam_optical_frame");
      CHECK(mounts->transforms[0].transform.translation.z == Approx(0.4));
      CHECK(mounts->transforms[1].child_frame_id == "lidar2d");
    } else if (m.getTopic() == "/lidar2d/scan") {
      const auto scan = m.instantiate<sensor_msgs::LaserScan>();
      REQUIRE(scan->ranges.size() == 5);
      CHECK(std::isinf(scan->ranges[1]));  // REP 117: no return
      CHECK(scan->ranges[4] == 4.0f);
      CHECK(scan->angle_min == Approx(-M_PI / 2));
      CHECK(scan->angle_increment == Approx(M_PI / 4));
      CHECK(scan->header.frame_id == "lidar2d");
    } else if (m.getTopic() == "/front_cam/image_raw") {
      const auto image = m.instantiate<sensor_msgs::Image>();
      CHECK(image->encoding == "rgb8");
      CHECK(image->header.frame_id == "front_cam_optical_frame");
      CHECK(image->data == std::vector<std::uint8_t>(24, 7));
    } else if (m.getTopic() == "/front_cam/detections") {
      CHECK(m.instantiate<std_msgs::String>()->data ==
            "[{\"box\":[0.5,0.25,2.5,1.5],\"confidence\":0.75,\"label\":\"chair\"}]");
    } else if (m.getTopic() == "/odom") {
      const auto odometry = m.instantiate<nav_msgs::Odometry>();
      CHECK(odometry->header.frame_id == "odom");
      CHECK(odometry->child_frame_id == "base_link");
      CHECK(odometry->pose.pose.position.x == Approx(m.getTime().toSec() - kBagEpochS));
    } else if (m.getTopic() == "/ground_truth/pose_in_map") {
      const auto truth = m.instantiate<geometry_msgs::PoseStamped>();
      CHECK(truth->header.frame_id == "map");
      CHECK(truth->pose.position.y == Approx(1.1));
    } else if (m.getTopic() == "/vireloc/lost") {
      CHECK(m.instantiate<std_msgs::Int32>()->data == 2);
    }
  }
}

TEST_CASE("bag recorder: a run that fails leaves no bag and no temporary", "[ros]") {
  const std::string path = TempBag("failed");
  {
    BagSessionRecorder recorder(path);
    REQUIRE(recorder.Begin(TestRig()).ok());
    Instant mapping(0, -1, Pose::Identity());
    REQUIRE(recorder.Record(mapping.recorded).ok());
  }  // no Finish
  CHECK_FALSE(std::filesystem::exists(path));
  int temporaries = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    temporaries +=
        entry.path().filename().string().rfind("vireloc_recorder_failed.bag.tmp.", 0) == 0;
  CHECK(temporaries == 0);
}

TEST_CASE("bag recorder: misuse and unwritable places are errors", "[ros]") {
  BagSessionRecorder early(TempBag("early"));
  Instant mapping(0, -1, Pose::Identity());
  CHECK_FALSE(early.Record(mapping.recorded).ok());
  CHECK_FALSE(early.Finish().ok());
  BagSessionRecorder nowhere("/nonexistent-folder/x.bag");
  auto began = nowhere.Begin(TestRig());
  REQUIRE_FALSE(began.ok());
  CHECK(began.message().find("/nonexistent-folder/x.bag: cannot write the bag") == 0);
  BagSessionRecorder recorder(TempBag("bad_camera"));
  REQUIRE(recorder.Begin(TestRig()).ok());
  mapping.cameras[0].camera.camera_id = 3;
  auto recorded = recorder.Record(mapping.recorded);
  REQUIRE_FALSE(recorded.ok());
  CHECK(recorded.message().find("camera id 3 is not in the rig") != std::string::npos);
}

TEST_CASE("bag recorder: ROS names from rig names", "[ros]") {
  CHECK(RosName("forward") == "forward");
  CHECK(RosName("front cam-2") == "front_cam_2");
  CHECK(RosName("2d") == "s_2d");
  CHECK(RosName("") == "s_");
}

}  // namespace vireloc::ros1
