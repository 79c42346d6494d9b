#include "sim/rig/rig_config.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

std::string RigPath(const std::string& name) {
  return std::string(VIRELOC_SOURCE_DIR) + "/scenarios/rigs/" + name;
}

const char* kInlineRig = R"(
cameras:
  - name: cam
    camera_info:
      image_width: 320
      image_height: 240
      camera_matrix: {rows: 3, cols: 3, data: [300, 0, 160, 0, 300, 120, 0, 0, 1]}
      distortion_model: plumb_bob
      distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}
    X_BC: {xyz: [0.1, 0.2, 0.3], quaternion_wxyz: [0.5, -0.5, 0.5, -0.5]}
lidars:
  - name: l3d
    X_BL: {xyz: [0, 0, 1.5], rpy_deg: [0, 0, 90]}
    multi_beam: {ring_count: 16, min_elevation_deg: -15, max_elevation_deg: 15,
                 azimuth_step_deg: 0.4, min_range_m: 0.3, max_range_m: 80}
    noise: {range_sigma_m: 0.03, dropout_probability: 0.1}
)";

Result<RigConfig> Parse(const std::string& text) {
  return ParseRigConfig(YAML::Load(text), "rig.yaml", ".");
}

std::string Mutated(const std::string& from, const std::string& to) {
  std::string text = kInlineRig;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("every shipped rig in scenarios/rigs loads and validates") {
  int rig_count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RigPath(""))) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path());
    const auto rig = LoadRigConfig(entry.path().string());
    INFO(rig.message());
    CHECK(rig.ok());
    ++rig_count;
  }
  CHECK(rig_count >= 2);
}

TEST_CASE("forward_upward rig: forward optical axis is +x_W when the robot faces +x") {
  const auto rig = LoadRigConfig(RigPath("forward_upward.yaml"));
  REQUIRE(rig.ok());
  REQUIRE(rig->cameras.size() == 2);
  REQUIRE(rig->lidars.size() == 1);
  const CameraMount& forward = rig->cameras[0];
  CHECK(forward.name == "forward");
  CHECK(forward.calibration.width_px == 640);
  CHECK(forward.calibration.height_px == 480);

  const Pose X_WB = PlanarPose(2.0, -1.0, 0.0);
  const Pose X_WC = X_WB * forward.X_BC;
  const Eigen::Matrix3d R_WC = X_WC.linear();
  CHECK((R_WC.col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-9);  // optical axis z_C
  CHECK((R_WC.col(0) + Eigen::Vector3d::UnitY()).norm() < 1e-9);  // image right = robot right
  CHECK((R_WC.col(1) + Eigen::Vector3d::UnitZ()).norm() < 1e-9);  // image down = world down
  CHECK(X_WC.translation().isApprox(Eigen::Vector3d(2.2, -1.0, 1.0), 1e-12));

  // Facing +y, the same camera looks along +y_W.
  const Pose X_WC_turned = PlanarPose(0, 0, 0.5 * kPi) * forward.X_BC;
  CHECK((X_WC_turned.linear().col(2) - Eigen::Vector3d::UnitY()).norm() < 1e-9);

  // The upward camera looks up 75 deg above the horizon, still straight ahead.
  const CameraMount& upward = rig->cameras[1];
  const Eigen::Vector3d axis_W = (X_WB * upward.X_BC).linear().col(2);
  CHECK(std::asin(axis_W.z()) * 180.0 / kPi == Approx(75.0).margin(1e-9));
  CHECK(std::abs(axis_W.y()) < 1e-9);
  CHECK(axis_W.x() > 0.0);

  const render::LidarModel& lidar = rig->lidars[0].model;
  CHECK(lidar.RingCount() == 1);
  CHECK(lidar.azimuth_count == 1440);
  CHECK(lidar.min_range_m == 0.1);
  CHECK(lidar.max_range_m == 30.0);
}

TEST_CASE("outdoor rig carries a 32-beam LiDAR") {
  const auto rig = LoadRigConfig(RigPath("outdoor.yaml"));
  REQUIRE(rig.ok());
  REQUIRE(rig->lidars.size() == 1);
  CHECK(rig->lidars[0].model.RingCount() == 32);
  CHECK(rig->lidars[0].model.RayCount() == 32 * 1800);
  REQUIRE(rig->cameras.size() == 1);
  CHECK(rig->cameras[0].far_m == 300.0);
}

TEST_CASE("inline intrinsics, quaternion extrinsics and LiDAR noise") {
  const auto rig = Parse(kInlineRig);
  INFO(rig.message());
  REQUIRE(rig.ok());
  const CameraMount& camera = rig->cameras[0];
  CHECK(camera.calibration.width_px == 320);
  // q = (0.5, -0.5, 0.5, -0.5) is the forward-looking optical rotation.
  CHECK((camera.X_BC.linear().col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-9);
  CHECK(camera.X_BC.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  const LidarMount& lidar = rig->lidars[0];
  CHECK(lidar.model.RingCount() == 16);
  CHECK(lidar.model.range_noise_sigma_m == 0.03);
  CHECK(lidar.model.dropout_probability == 0.1);
  CHECK((lidar.X_BL.linear().col(0) - Eigen::Vector3d::UnitY()).norm() < 1e-9);

  const std::vector<CameraInfo> infos = rig->CameraInfos();
  REQUIRE(infos.size() == 1);
  CHECK(infos[0].camera_id == 0);
  CHECK(infos[0].name == "cam");
  CHECK(infos[0].intrinsics.fx_px == 300.0);
  CHECK(infos[0].X_BC.isApprox(camera.X_BC));
}

TEST_CASE("bad rig fields are errors naming file and field") {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {Mutated("name: cam", "name: \"a/b\""), "cameras[0].name = a/b"},
      {Mutated("name: l3d", "name: cam"), "lidars[0].name = cam"},
      {Mutated("xyz: [0.1, 0.2, 0.3]", "xyz: [0.1, 0.2]"), "cameras[0].X_BC.xyz"},
      {Mutated("quaternion_wxyz: [0.5, -0.5, 0.5, -0.5]", "quaternion_wxyz: [1, 1, 0, 0]"),
       "cameras[0].X_BC.quaternion_wxyz"},
      {Mutated("rpy_deg: [0, 0, 90]", "rpy_deg: [0, 0, 90], quaternion_wxyz: [1, 0, 0, 0]"),
       "lidars[0].X_BL"},
      {Mutated("ring_count: 16", "ring_count: 0"), "lidars[0].multi_beam.ring_count = 0"},
      {Mutated("azimuth_step_deg: 0.4", "azimuth_step_deg: -1"),
       "lidars[0].multi_beam.azimuth_step_deg = -1"},
      {Mutated("max_range_m: 80", "max_range_m: 0.1"), "lidars[0].multi_beam.max_range_m = 0.1"},
      {Mutated("dropout_probability: 0.1", "dropout_probability: 1.5"),
       "lidars[0].noise.dropout_probability = 1.5"},
      {Mutated("noise:", "noize:"), "lidars[0].noize"},
      {Mutated("data: [0, 0, 0, 0, 0]", "data: [0.1, 0, 0, 0, 0]"), "cameras[0].camera_info"},
      {Mutated("image_width: 320", "image_width: 0"), "cameras[0].camera_info.image_width = 0"},
      {Mutated("    X_BC:", "    near_m: -1\n    X_BC:"), "cameras[0].near_m = -1"},
      {Mutated("multi_beam:",
               "planar: {fov_deg: 360, step_deg: 1, min_range_m: 0, max_range_m: 9}\n"
               "    multi_beam:"),
       "lidars[0]"},
      {std::string(kInlineRig) + "extra: 1\n", "extra = 1"},
      {"cameras: []\n", "at least one sensor"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const auto rig = Parse(c.text);
    REQUIRE_FALSE(rig.ok());
    INFO(rig.message());
    CHECK(rig.message().rfind("rig.yaml: ", 0) == 0);
    CHECK(rig.message().find(c.expected) != std::string::npos);
  }
}

TEST_CASE("a camera's sensor and auto-exposure are read, checked and named") {
  const std::string with_sensor =
      Mutated("X_BC:",
              "sensor: {full_well_electrons: 6000, read_noise_electrons: 3}\n    "
              "auto_exposure: {enabled: false, max_gain: 8}\n    X_BC:");
  auto rig = Parse(with_sensor);
  INFO(rig.message());
  REQUIRE(rig.ok());
  CHECK(rig->cameras[0].full_well_electrons == 6000.0);
  CHECK(rig->cameras[0].read_noise_electrons == 3.0);
  CHECK_FALSE(rig->cameras[0].auto_exposure.enabled);
  CHECK(rig->cameras[0].auto_exposure.max_gain == 8.0);
  auto bad_gain = Parse(Mutated("X_BC:", "auto_exposure: {max_gain: 0.5}\n    X_BC:"));
  REQUIRE_FALSE(bad_gain.ok());
  CHECK(bad_gain.message().find("cameras[0].auto_exposure.max_gain = 0.5") != std::string::npos);
  auto bad_well = Parse(Mutated("X_BC:", "sensor: {full_well_electrons: 5}\n    X_BC:"));
  REQUIRE_FALSE(bad_well.ok());
  CHECK(bad_well.message().find("cameras[0].sensor.full_well_electrons = 5") != std::string::npos);
  auto unknown = Parse(Mutated("X_BC:", "auto_exposure: {speed: 2}\n    X_BC:"));
  REQUIRE_FALSE(unknown.ok());
  CHECK(unknown.message().find("auto_exposure.speed") != std::string::npos);
}

TEST_CASE("a rig naming a missing camera file says which file") {
  const auto rig = Parse(R"(
cameras:
  - name: cam
    camera_info: nothere.yaml
    X_BC: {xyz: [0, 0, 1], rpy_deg: [-90, 0, -90]}
)");
  REQUIRE_FALSE(rig.ok());
  CHECK(rig.message().find("cameras[0].camera_info = nothere.yaml") != std::string::npos);
  CHECK(rig.message().find("not found") != std::string::npos);
  const auto no_rig = LoadRigConfig("/nonexistent/rig.yaml");
  REQUIRE_FALSE(no_rig.ok());
  CHECK(no_rig.message().find("/nonexistent/rig.yaml") != std::string::npos);
}

}  // namespace vireloc::sim
