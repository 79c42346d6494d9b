#include "sim/rig/snapshot_render.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/rig/capture_files.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/rig/sensor_rig.hpp"
#include "sim/world/world.hpp"
#include "vireloc/file_io.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

SnapshotOutcome Failed(int exit_code, std::string message) {
  SnapshotOutcome outcome;
  outcome.exit_code = exit_code;
  outcome.message = std::move(message);
  return outcome;
}

// The default rig lives in the source tree; look from the working directory first
// (ci/demo.sh runs from the root), then from where the build was configured.
std::string DefaultRigPath() {
  if (std::filesystem::exists(kDefaultRigPath)) return kDefaultRigPath;
  return std::string(VIRELOC_SOURCE_DIR) + "/" + kDefaultRigPath;
}

nlohmann::json PoseJson(const Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"xyz", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

nlohmann::json DescribeCapture(const SnapshotRequest& request, const RigCapture& capture,
                               const RigConfig& rig) {
  nlohmann::json json;
  json["scene"] = request.scene_path;
  json["rig"] = rig.source;
  json["lighting"] = request.lighting;
  json["seed"] = request.seed;
  json["X_WB"] = PoseJson(capture.X_WB);
  for (const CameraCapture& camera : capture.cameras) {
    const CameraCalibration& c = rig.cameras[camera.camera_index].calibration;
    json["cameras"].push_back({{"name", camera.name},
                               {"X_WC", PoseJson(camera.X_WC)},
                               {"width_px", c.width_px},
                               {"height_px", c.height_px},
                               {"fx_px", c.fx_px},
                               {"fy_px", c.fy_px},
                               {"cx_px", c.cx_px},
                               {"cy_px", c.cy_px},
                               {"exposure", camera.exposure.exposure},
                               {"gain", camera.exposure.gain}});
  }
  for (const LidarCapture& lidar : capture.lidars) {
    json["lidars"].push_back({{"name", lidar.name},
                              {"X_WL", PoseJson(lidar.X_WL)},
                              {"rays", lidar.scan.RayCount()},
                              {"returns", lidar.scan.ReturnCount()}});
  }
  return json;
}

std::string PoseOutsideMessage(const SnapshotRequest& request) {
  std::ostringstream message;
  message << request.scene_path << ": pose = " << request.x_m << "," << request.y_m << ","
          << request.yaw_deg << ": must be a free spot on the floor (a robot of radius "
          << request.robot_radius_m << " m there is outside the map or touches an obstacle)";
  return message.str();
}

}  // namespace

SnapshotOutcome RenderSnapshot(const SnapshotRequest& request,
                               const std::function<void(const std::string&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto note = [&](const std::string& text) {
    if (!progress) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream line;
    line.precision(1);
    line << std::fixed << text << " (" << seconds << " s)";
    progress(line.str());
  };

  auto rig = LoadRigConfig(request.rig_path.empty() ? DefaultRigPath() : request.rig_path);
  if (!rig.ok()) return Failed(2, rig.message());
  auto preset = LightingPresetFromName(request.lighting);
  if (!preset.ok()) return Failed(2, "lighting = " + request.lighting + ": " + preset.message());
  if (request.out_dir.empty()) return Failed(2, "out_dir: empty: needs an output folder");

  note("loading scene " + request.scene_path);
  auto world = World::Load(request.scene_path);
  if (!world.ok()) return Failed(2, world.message());
  LightingSpec spec;
  spec.preset = *preset;
  if (Status status = world->CheckLighting(spec); !status.ok()) return Failed(2, status.message());
  if (!world->IsFree(request.x_m, request.y_m, request.robot_radius_m)) {
    return Failed(2, PoseOutsideMessage(request));
  }
  // Only valid input makes a folder; an unusable one is found before rendering.
  std::error_code error;
  std::filesystem::create_directories(request.out_dir, error);
  if (error) {
    return Failed(
        2, "out_dir = " + request.out_dir + ": cannot create the folder: " + error.message());
  }

  note("scene loaded, " + std::to_string(world->geometry().TriangleCount()) +
       " triangles; building sensors");
  auto sensors = SensorRig::Create(*rig, world->geometry());
  if (!sensors.ok()) return Failed(1, sensors.message());
  const Pose X_WB = PlanarPose(request.x_m, request.y_m, request.yaw_deg * kPi / 180.0);
  note("rendering");
  const render::Lighting lighting = world->Lighting(spec);
  auto capture = sensors->CaptureSettled(X_WB, lighting, request.seed, 0);
  if (!capture.ok()) return Failed(1, capture.message());

  auto written = WriteCaptureFiles(*capture, request.out_dir);
  if (!written.ok()) return Failed(1, written.message());
  const std::string json_path = (std::filesystem::path(request.out_dir) / "render.json").string();
  const std::string json = DescribeCapture(request, *capture, *rig)
                               .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                           "\n";
  if (Status saved =
          WriteFileAtomically(json_path, std::vector<std::uint8_t>(json.begin(), json.end()));
      !saved.ok()) {
    return Failed(1, saved.message());
  }

  SnapshotOutcome outcome;
  outcome.files = std::move(written).value();
  outcome.files.push_back(json_path);
  note("wrote " + std::to_string(outcome.files.size()) + " files to " + request.out_dir);
  return outcome;
}

}  // namespace vireloc::sim
