// The robot's sensors in one world: every camera and LiDAR of a RigConfig, ready to
// capture from a base pose X_WB. Cameras with the same pinhole model share one
// OsmesaCamera (the scene is uploaded once per distinct model); all LiDARs share one
// Embree BVH. Noise seeds come from (scenario seed, frame index, sensor index) via
// DeriveSeed. Cameras with auto-exposure (rig_config.hpp) carry its state from
// frame to frame, as a real camera does: a frame is reproducible from the same
// state, and SettleExposure gives every camera, from the reference setting, the
// state it reaches standing at a pose (a robot just put down, a render from nowhere),
// whatever it captured before.
//
// What it leaves to others: the robot's motion (differential_drive.hpp), the pose
// the SDK is told (primary_slam_pose.hpp), detections (simulated_detector.hpp),
// writing files (the CLI).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "renderers/embree/embree_lidar.hpp"
#include "renderers/osmesa/osmesa_camera.hpp"
#include "sim/rig/rig_config.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct SensorRigOptions {
  render::OsmesaCameraOptions camera;
  render::EmbreeLidarOptions lidar;
};

struct CameraCapture {
  std::string name;
  int camera_index = 0;          // index in RigConfig::cameras (= SDK camera_id)
  Pose X_WC = Pose::Identity();  // X_WB * X_BC at capture time
  ExposureSetting exposure;      // what the frame was taken with
  render::CameraFrame frame;
};

struct LidarCapture {
  std::string name;
  int lidar_index = 0;           // index in RigConfig::lidars
  Pose X_WL = Pose::Identity();  // X_WB * X_BL at capture time
  render::LidarScan scan;        // points in L
};

struct RigCapture {
  Pose X_WB = Pose::Identity();        // the ground-truth base pose it was taken from
  std::vector<CameraCapture> cameras;  // in RigConfig order
  std::vector<LidarCapture> lidars;
};

class SensorRig {
 public:
  // Uploads `geometry` to one OsmesaCamera per distinct pinhole model and builds the
  // LiDAR BVH (only when the rig has cameras / LiDARs). Fails when a model is
  // invalid, the geometry is rejected, or a GL context cannot be made; the message
  // names the sensor. `geometry` need not outlive the rig.
  static Result<SensorRig> Create(RigConfig config, const render::SceneGeometry& geometry,
                                  const SensorRigOptions& options = {});
  SensorRig(SensorRig&&) noexcept;
  SensorRig& operator=(SensorRig&&) noexcept;
  ~SensorRig();

  const RigConfig& config() const;
  int camera_count() const;
  int lidar_count() const;
  // The stream index DeriveSeed uses: cameras 0..n-1, then LiDARs n..n+m-1.
  int CameraSensorIndex(int camera_index) const { return camera_index; }
  int LidarSensorIndex(int lidar_index) const { return camera_count() + lidar_index; }

  // Every sensor from base pose X_WB (robot base B in world W) under `lighting`.
  // An auto-exposed camera reads lighting.exposure as exposure compensation and
  // sets exposure and gain itself; the sensor constants are the camera's own.
  // Fails only on a broken rig (never for a valid config); captures in rig order.
  Result<RigCapture> Capture(const Pose& X_WB, const render::Lighting& lighting,
                             std::uint64_t scenario_seed, std::uint64_t frame_index);
  // One camera: RGB, ids and depth. Fails on an out-of-range index.
  Result<CameraCapture> CaptureCamera(int camera_index, const Pose& X_WB,
                                      const render::Lighting& lighting, std::uint64_t scenario_seed,
                                      std::uint64_t frame_index);
  // Renders each auto-exposed camera at X_WB from the reference setting until its
  // exposure settles (at most 8 frames: then it stays at the last step; nothing is
  // returned): call it where a camera starts looking.
  Status SettleExposure(const Pose& X_WB, const render::Lighting& lighting,
                        std::uint64_t scenario_seed, std::uint64_t frame_index);
  // SettleExposure, then Capture, without rendering the settled frame twice: a camera
  // whose last settling frame left its setting alone returns that frame, which is the
  // one Capture would render next. Same result as the two calls.
  Result<RigCapture> CaptureSettled(const Pose& X_WB, const render::Lighting& lighting,
                                    std::uint64_t scenario_seed, std::uint64_t frame_index);
  // The setting camera `camera_index`'s next frame will use.
  ExposureSetting Exposure(int camera_index) const;
  // One camera's ids and depth only (frame.rgb empty): for the simulated detector.
  Result<CameraCapture> CaptureCameraIdsAndDepth(int camera_index, const Pose& X_WB);
  // One LiDAR. Fails on an out-of-range index.
  Result<LidarCapture> ScanLidar(int lidar_index, const Pose& X_WB, std::uint64_t scenario_seed,
                                 std::uint64_t frame_index) const;

  // Thread safety: cameras own GL contexts, so one thread at a time may call the
  // Capture* methods of one rig; ScanLidar is const and thread-safe.

 private:
  // Settles camera `camera_index` (auto-exposure on) from the reference setting; the
  // last frame when it settled (taken at the setting it keeps), nullopt when it ran
  // out of frames still stepping.
  Result<std::optional<CameraCapture>> SettleCamera(int camera_index, const Pose& X_WB,
                                                    const render::Lighting& lighting,
                                                    std::uint64_t scenario_seed,
                                                    std::uint64_t frame_index);
  // The rig capture with each camera's frame from `camera_frame`, then every LiDAR.
  template <typename CameraFrameFn>
  Result<RigCapture> CaptureWith(const Pose& X_WB, std::uint64_t scenario_seed,
                                 std::uint64_t frame_index, CameraFrameFn camera_frame);
  struct Impl;
  explicit SensorRig(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc::sim
