#include "sim/rig/snapshot_render.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "sim/rig/capture_files.hpp"

namespace vireloc::sim {
namespace {

std::string SourcePath(const std::string& relative) {
  return std::string(VIRELOC_SOURCE_DIR) + "/" + relative;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh folder per test case (ctest may run cases in parallel).
std::string ScratchDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(VIRELOC_BINARY_DIR) / "test_scratch" / "sim_rig" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string WriteScene(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

SnapshotRequest BoxRequest(const std::string& out_dir) {
  SnapshotRequest request;
  request.scene_path = SourcePath("tests/sim/rig/data/tiny_box.yaml");
  request.out_dir = out_dir;
  return request;
}

}  // namespace

TEST_CASE("a snapshot writes every camera's PNGs and every LiDAR's CSV") {
  const std::string dir = ScratchDir("snapshot_ok");
  SnapshotRequest request = BoxRequest(dir + "/out");
  request.x_m = 0.5;
  request.yaw_deg = 90.0;
  std::vector<std::string> notes;
  const SnapshotOutcome outcome =
      RenderSnapshot(request, [&](const std::string& note) { notes.push_back(note); });
  INFO(outcome.message);
  REQUIRE(outcome.exit_code == 0);
  CHECK(outcome.files.size() == 8);
  CHECK_FALSE(notes.empty());

  const cv::Mat rgb = cv::imread(dir + "/out/forward.png", cv::IMREAD_UNCHANGED);
  REQUIRE(rgb.type() == CV_8UC3);
  CHECK(rgb.cols == 640);
  const cv::Mat ids = cv::imread(dir + "/out/upward_ids.png", cv::IMREAD_UNCHANGED);
  REQUIRE(ids.type() == CV_16UC1);
  CHECK(ids.at<std::uint16_t>(240, 320) > 0);  // the ceiling
  const cv::Mat depth = cv::imread(dir + "/out/forward_depth.png", cv::IMREAD_UNCHANGED);
  REQUIRE(depth.type() == CV_16UC1);
  // Facing +y from y = 0, camera 0.2 m ahead: the wall's inner face is 1.75 m away.
  CHECK(depth.at<std::uint16_t>(240, 320) == Approx(1750).margin(10));

  std::istringstream csv(ReadText(dir + "/out/lidar2d.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "x,y,z,range,object_id");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  CHECK(rows == 1440);
  CHECK(ReadText(dir + "/out/render.json").find("\"X_WC\"") != std::string::npos);
}

TEST_CASE("bad snapshot input exits 2 naming the file and the field") {
  const std::string dir = ScratchDir("snapshot_bad");
  const std::string box = ReadText(SourcePath("tests/sim/rig/data/tiny_box.yaml"));
  struct Case {
    std::string what;
    SnapshotRequest request;
    std::vector<std::string> expected;  // all must appear in the message
  };
  std::vector<Case> cases;
  auto add = [&](std::string what, SnapshotRequest request, std::vector<std::string> expected) {
    cases.push_back({std::move(what), std::move(request), std::move(expected)});
  };

  SnapshotRequest request = BoxRequest(dir + "/out");
  request.scene_path = WriteScene(dir, "unknown_key.yaml", box + "colour: red\n");
  add("unknown scene key", request, {"unknown_key.yaml", "colour"});

  request = BoxRequest(dir + "/out");
  request.scene_path = WriteScene(
      dir, "missing_asset.yaml",
      box +
          "objects:\n  - {name: ghost, asset: \"BlendSwap-CC-0#no_such_model\", label: chair, "
          "position_m: [1, 1]}\n");
  add("missing asset", request, {"missing_asset.yaml", "no_such_model"});

  request = BoxRequest(dir + "/out");
  request.scene_path = dir + "/no_scene.yaml";
  add("missing scene file", request, {"no_scene.yaml"});

  request = BoxRequest(dir + "/out");
  request.x_m = 10.0;
  add("pose outside the map", request, {"tiny_box.yaml", "pose = 10,0,0"});

  request = BoxRequest(dir + "/out");
  request.y_m = 1.9;  // inside the wall's footprint for a 0.25 m robot
  add("pose against a wall", request, {"tiny_box.yaml", "pose = 0,1.9,0"});

  request = BoxRequest(dir + "/out");
  request.lighting = "noon";
  add("unknown lighting", request, {"lighting = noon"});

  request = BoxRequest(dir + "/out");
  request.rig_path = dir + "/bad_rig.yaml";
  std::ofstream(request.rig_path) << "cameras:\n  - name: cam\n    X_BC: {xyz: [0, 0, 1]}\n";
  add("bad rig", request, {"bad_rig.yaml", "cameras[0].camera_info"});

  request = BoxRequest("/proc/no_such_dir/out");
  add("output folder that cannot be made", request, {"out_dir = /proc/no_such_dir/out"});

  for (const Case& c : cases) {
    INFO(c.what);
    const SnapshotOutcome outcome = RenderSnapshot(c.request);
    INFO(outcome.message);
    CHECK(outcome.exit_code == 2);
    for (const std::string& expected : c.expected) {
      CHECK(outcome.message.find(expected) != std::string::npos);
    }
  }
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST_CASE("depth PNG millimetres round and saturate") {
  CHECK(DepthToMillimetres(0.0f) == 0);
  CHECK(DepthToMillimetres(std::nanf("")) == 0);
  CHECK(DepthToMillimetres(1.2344f) == 1234);
  CHECK(DepthToMillimetres(1.2346f) == 1235);
  CHECK(DepthToMillimetres(65.5349f) == 65535);
  CHECK(DepthToMillimetres(150.0f) == 65535);
}

}  // namespace vireloc::sim
