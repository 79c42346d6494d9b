#include "sim/rig/sensor_rig.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/world/world.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

std::string SourcePath(const std::string& relative) {
  return std::string(VIRELOC_SOURCE_DIR) + "/" + relative;
}

World LoadWorld(const std::string& relative) {
  auto world = World::Load(SourcePath(relative));
  INFO(world.message());
  REQUIRE(world.ok());
  return *world;
}

RigConfig ForwardUpwardRig(bool lidar_noise) {
  auto rig = LoadRigConfig(SourcePath("scenarios/rigs/forward_upward.yaml"));
  INFO(rig.message());
  REQUIRE(rig.ok());
  if (!lidar_noise) rig->lidars[0].model.range_noise_sigma_m = 0.0;
  return *rig;
}

SensorRig MakeRig(const RigConfig& config, const World& world) {
  auto rig = SensorRig::Create(config, world.geometry());
  INFO(rig.message());
  REQUIRE(rig.ok());
  return std::move(rig).value();
}

float DepthAt(const render::CameraFrame& frame, int u, int v) {
  return frame.depth_m[static_cast<std::size_t>(v) * frame.width_px + u];
}

// The ray of a full-circle planar scan that points along L's +x.
int ForwardRay(const render::LidarModel& model) {
  return static_cast<int>(std::lround(-model.azimuth_start_rad / model.azimuth_step_rad));
}

double MeanGrey(const render::CameraFrame& frame) {
  const double sum = std::accumulate(frame.rgb.begin(), frame.rgb.end(), 0.0);
  return sum / static_cast<double>(frame.rgb.size());
}

}  // namespace

TEST_CASE("rig extrinsics put depths and ranges where the box room's walls are") {
  const World world = LoadWorld("tests/sim/rig/data/tiny_box.yaml");
  const RigConfig config = ForwardUpwardRig(/*lidar_noise=*/false);
  SensorRig rig = MakeRig(config, world);
  REQUIRE(rig.camera_count() == 2);
  REQUIRE(rig.lidar_count() == 1);
  CHECK(rig.LidarSensorIndex(0) == 2);

  render::Lighting lighting = world.Lighting(LightingSpec{});
  // Inner wall faces: x = +-2.95 m, y = +-1.95 m; ceiling at 2.5 m (data/tiny_box.yaml).
  // Forward camera at x_B = 0.2 m, LiDAR at x_B = 0.25 m, upward camera 75 deg up at
  // (0.1, 0, 1.1) in B.
  struct Case {
    Pose X_WB;
    double forward_depth_m;
    double lidar_range_m;
  };
  const std::vector<Case> cases = {
      {PlanarPose(0.5, 0.3, 0.0), 2.95 - 0.7, 2.95 - 0.75},
      {PlanarPose(0.5, 0.3, 0.5 * kPi), 1.95 - 0.5, 1.95 - 0.55},
      {PlanarPose(-1.0, -0.5, kPi), 2.95 - 1.2, 2.95 - 1.25},
  };
  for (const Case& c : cases) {
    auto capture = rig.Capture(c.X_WB, lighting, 1, 0);
    REQUIRE(capture.ok());
    REQUIRE(capture->cameras.size() == 2);
    const CameraCapture& forward = capture->cameras[0];
    CHECK(forward.X_WC.isApprox(c.X_WB * config.cameras[0].X_BC, 1e-12));
    // A wall square to the optical axis has the same z-depth at every pixel on it.
    for (const auto& [u, v] :
         std::vector<std::pair<int, int>>{{320, 240}, {100, 200}, {600, 300}}) {
      CHECK(DepthAt(forward.frame, u, v) == Approx(c.forward_depth_m).margin(0.01));
    }
    const LidarCapture& lidar = capture->lidars[0];
    CHECK(lidar.X_WL.isApprox(c.X_WB * config.lidars[0].X_BL, 1e-12));
    const int ray = ForwardRay(config.lidars[0].model);
    REQUIRE(lidar.scan.HasReturn(ray));
    CHECK(lidar.scan.ranges_m[ray] == Approx(c.lidar_range_m).margin(1e-3));
    // In the sensor frame the forward return lies on +x_L.
    CHECK(lidar.scan.points_L[ray].x() == Approx(c.lidar_range_m).margin(1e-3));
    CHECK(std::abs(lidar.scan.points_L[ray].y()) < 1e-3);
  }

  // Upward camera: the optical axis meets the ceiling 1.4 m up at 75 deg elevation.
  auto upward = rig.CaptureCamera(1, PlanarPose(0, 0, 0), lighting, 1, 0);
  REQUIRE(upward.ok());
  const double expected_m = (2.5 - 1.1) / std::sin(75.0 * kPi / 180.0);
  CHECK(DepthAt(upward->frame, 320, 240) == Approx(expected_m).margin(0.01));

  CHECK_FALSE(rig.CaptureCamera(2, PlanarPose(0, 0, 0), lighting, 1, 0).ok());
  CHECK_FALSE(rig.ScanLidar(-1, PlanarPose(0, 0, 0), 1, 0).ok());
}

TEST_CASE("same seed and frame give identical images and scans, other seeds differ") {
  const World world = LoadWorld("tests/sim/rig/data/tiny_box.yaml");
  SensorRig rig = MakeRig(ForwardUpwardRig(/*lidar_noise=*/true), world);
  render::Lighting lighting = world.Lighting(LightingSpec{});
  REQUIRE(lighting.sensor_noise);
  const Pose X_WB = PlanarPose(0.3, -0.2, 0.4);
  // The rig has been somewhere much darker before: settling starts afresh.
  render::Lighting dim = lighting;
  dim.ambient_rgb *= 0.02f;
  dim.sun_intensity *= 0.02f;
  REQUIRE(rig.SettleExposure(X_WB, dim, 42, 7).ok());
  REQUIRE(rig.Exposure(0).gain > 1.0);
  REQUIRE(rig.SettleExposure(X_WB, lighting, 42, 7).ok());
  auto a = rig.Capture(X_WB, lighting, 42, 7);
  auto b = rig.Capture(X_WB, lighting, 42, 7);
  auto other_frame = rig.Capture(X_WB, lighting, 42, 8);
  auto other_seed = rig.Capture(X_WB, lighting, 43, 7);
  REQUIRE((a.ok() && b.ok() && other_frame.ok() && other_seed.ok()));
  // A rig of its own, settled at the same pose, takes the same frame.
  SensorRig fresh = MakeRig(ForwardUpwardRig(/*lidar_noise=*/true), world);
  REQUIRE(fresh.SettleExposure(X_WB, lighting, 42, 7).ok());
  auto again = fresh.Capture(X_WB, lighting, 42, 7);
  REQUIRE(again.ok());
  for (std::size_t i = 0; i < a->cameras.size(); ++i) {
    CHECK(a->cameras[i].frame.rgb == b->cameras[i].frame.rgb);
    CHECK(a->cameras[i].frame.rgb == again->cameras[i].frame.rgb);
    CHECK(a->cameras[i].frame.instance_ids == b->cameras[i].frame.instance_ids);
    CHECK(a->cameras[i].frame.depth_m == b->cameras[i].frame.depth_m);
    CHECK(a->cameras[i].frame.rgb != other_frame->cameras[i].frame.rgb);
    CHECK(a->cameras[i].frame.rgb != other_seed->cameras[i].frame.rgb);
  }
  // CaptureSettled is SettleExposure then Capture, the settled frame rendered once.
  SensorRig one_call = MakeRig(ForwardUpwardRig(/*lidar_noise=*/true), world);
  REQUIRE(one_call.SettleExposure(X_WB, dim, 42, 7).ok());  // whatever it saw before
  auto settled = one_call.CaptureSettled(X_WB, lighting, 42, 7);
  REQUIRE(settled.ok());
  REQUIRE(settled->cameras.size() == a->cameras.size());
  for (std::size_t i = 0; i < a->cameras.size(); ++i) {
    CHECK(settled->cameras[i].frame.rgb == again->cameras[i].frame.rgb);
    CHECK(settled->cameras[i].exposure.exposure == again->cameras[i].exposure.exposure);
    CHECK(settled->cameras[i].exposure.gain == again->cameras[i].exposure.gain);
    CHECK(one_call.Exposure(static_cast<int>(i)).gain == fresh.Exposure(static_cast<int>(i)).gain);
  }
  CHECK(settled->lidars[0].scan.ranges_m == again->lidars[0].scan.ranges_m);
  // The two cameras share a renderer but not their noise.
  CHECK(a->cameras[0].frame.rgb != a->cameras[1].frame.rgb);
  const render::LidarScan& scan = a->lidars[0].scan;
  CHECK(scan.ranges_m == b->lidars[0].scan.ranges_m);
  CHECK(scan.ranges_m != other_frame->lidars[0].scan.ranges_m);
  CHECK(scan.ranges_m != other_seed->lidars[0].scan.ranges_m);
}

// RMS pixel noise (levels) of camera 0 at X_WB: two frames that differ only in
// their noise seed differ by sqrt(2) x the noise.
double NoiseLevels(SensorRig& rig, const Pose& X_WB, const render::Lighting& lighting) {
  auto a = rig.CaptureCamera(0, X_WB, lighting, 1, 0);
  auto b = rig.CaptureCamera(0, X_WB, lighting, 2, 0);
  REQUIRE((a.ok() && b.ok()));
  double sum2 = 0.0;
  for (std::size_t i = 0; i < a->frame.rgb.size(); ++i) {
    sum2 += std::pow(double(a->frame.rgb[i]) - b->frame.rgb[i], 2);
  }
  return std::sqrt(sum2 / a->frame.rgb.size() / 2.0);
}

TEST_CASE(
    "office from its centre: real texture for ORB, and dark is darker (fixed exposure) or noisier "
    "(auto-exposure)") {
  const World world = LoadWorld("scenes/office.yaml");
  SensorRig rig = MakeRig(ForwardUpwardRig(/*lidar_noise=*/true), world);
  const Pose X_WB = PlanarPose(0, 0, 0);

  LightingSpec day_spec;
  const render::Lighting day_lighting = world.Lighting(day_spec);
  REQUIRE(rig.SettleExposure(X_WB, day_lighting, 1, 0).ok());
  auto day = rig.CaptureCamera(0, X_WB, day_lighting, 1, 0);
  REQUIRE(day.ok());
  const render::CameraFrame& frame = day->frame;
  cv::Mat rgb(frame.height_px, frame.width_px, CV_8UC3,
              const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  std::vector<cv::KeyPoint> keypoints;
  cv::ORB::create(1000)->detect(grey, keypoints);
  INFO("ORB keypoints in the forward camera: " << keypoints.size());
  CHECK(keypoints.size() >= 500);
  const double day_noise = NoiseLevels(rig, X_WB, day_lighting);

  // Auto-exposure brings the dark office up to a usable brightness with gain, and
  // the gain brings the noise of the few electrons with it.
  LightingSpec dark_spec;
  dark_spec.preset = LightingPreset::kDark;
  const render::Lighting dark_lighting = world.Lighting(dark_spec);
  REQUIRE(rig.SettleExposure(X_WB, dark_lighting, 1, 0).ok());
  auto dark = rig.CaptureCamera(0, X_WB, dark_lighting, 1, 0);
  REQUIRE(dark.ok());
  const double dark_noise = NoiseLevels(rig, X_WB, dark_lighting);
  INFO("day: exposure " << day->exposure.exposure << " gain " << day->exposure.gain << " mean "
                        << MeanGrey(frame) << " noise " << day_noise);
  INFO("dark: exposure " << dark->exposure.exposure << " gain " << dark->exposure.gain << " mean "
                         << MeanGrey(dark->frame) << " noise " << dark_noise);
  CHECK(dark->exposure.exposure * dark->exposure.gain >
        10.0 * day->exposure.exposure * day->exposure.gain);
  CHECK(dark->exposure.gain > 2.0);
  CHECK(MeanGrey(dark->frame) > 0.6 * MeanGrey(frame));
  CHECK(dark_noise > 2.0 * day_noise);

  // With the exposure fixed, dark is simply darker.
  RigConfig manual = ForwardUpwardRig(/*lidar_noise=*/true);
  for (CameraMount& camera : manual.cameras) camera.auto_exposure.enabled = false;
  SensorRig fixed = MakeRig(manual, world);
  auto fixed_day = fixed.CaptureCamera(0, X_WB, day_lighting, 1, 0);
  auto fixed_dark = fixed.CaptureCamera(0, X_WB, dark_lighting, 1, 0);
  REQUIRE((fixed_day.ok() && fixed_dark.ok()));
  INFO("fixed exposure: mean grey day " << MeanGrey(fixed_day->frame) << ", dark "
                                        << MeanGrey(fixed_dark->frame));
  CHECK(MeanGrey(fixed_dark->frame) < 0.7 * MeanGrey(fixed_day->frame));

  auto scan = rig.ScanLidar(0, X_WB, 1, 0);
  REQUIRE(scan.ok());
  // Indoors every ray of the 30 m scanner hits something.
  CHECK(scan->scan.ReturnCount() == scan->scan.RayCount());
}

}  // namespace vireloc::sim
