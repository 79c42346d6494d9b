#include "sim/scenario/session/frame_mapper.hpp"

#include <cmath>

#include "sim/common/stopwatch.hpp"
#include "sim/rig/lidar_points_from_scan.hpp"
#include "sim/scenario/session/camera_images.hpp"
#include "sim/scenario/session/detector_seed.hpp"

namespace vireloc::sim {

Status FrameMapper::Map(const RobotState& state, const Pose& X_WB_slam,
                        const render::Lighting& lighting, std::uint64_t frame_index) {
  const ScenarioSpec& spec = *context_.spec;
  auto start = Clock::now();
  // The first frame: the cameras were on before the robot set off, settled.
  auto capture = exposure_settled_
                     ? context_.rig->Capture(state.X_WB, lighting, spec.seed, frame_index)
                     : context_.rig->CaptureSettled(state.X_WB, lighting, spec.seed, frame_index);
  if (!capture.ok()) return capture.status();
  exposure_settled_ = true;
  out_->capture_ms += MsSince(start);
  start = Clock::now();
  MappingFrame frame;
  frame.timestamp_s = state.time_s;
  frame.X_WB = X_WB_slam;
  for (const CameraCapture& camera : capture->cameras) {
    CameraImage view{cameras_[camera.camera_index], RgbView(camera.frame), std::nullopt};
    if (detector_) view.detections = Detect(camera, state, frame_index);
    frame.cameras.push_back(std::move(view));
  }
  const double detector_ms = MsSince(start);
  auto mapped = out_->mapper->AddFrame(frame);
  if (!mapped.ok())
    return Status::Error("mapping frame " + std::to_string(state.frame_index) + ": " +
                         mapped.message());
  out_->points_ms += mapped->points_ms;
  out_->objects_ms += detector_ms + mapped->objects_ms;
  start = Clock::now();
  for (const LidarCapture& scan : capture->lidars) {
    if (scan.lidar_index != lidar_) continue;
    const LidarPoints points =
        ToLidarPoints(scan.scan, context_.rig->config().lidars[lidar_].X_BL, state.time_s);
    // The LiDAR map is what the robot's SLAM accumulates: scans at its own poses,
    // the ones the SDK was told.
    if (cloud_builder_) cloud_builder_->AddScan(X_WB_slam, points);
    if (grid_builder_) grid_builder_->AddScan(X_WB_slam, points);
    out_->lidar_scan_poses_X_MB.push_back(X_WB_slam);
  }
  out_->grid_ms += MsSince(start);
  if (context_.recorder) {
    RecordedInstant instant{state.time_s,
                            -1,
                            X_WB_slam,
                            state.X_WB,
                            out_->map_frame.ToMap(state.X_WB),
                            &frame.cameras,
                            &capture->lidars};
    if (Status recorded = context_.recorder->Record(instant); !recorded.ok()) return recorded;
  }
  return Status::Ok();
}

std::vector<Detection> FrameMapper::Detect(const CameraCapture& camera, const RobotState& state,
                                           std::uint64_t frame_index) {
  const render::PinholeModel pinhole =
      context_.rig->config().cameras[camera.camera_index].Pinhole();
  std::vector<SimulatedDetectionTrace> trace;
  std::vector<Detection> detections = detector_->Detect(
      camera.frame, pinhole, camera.camera_index, state.time_s,
      DetectorSeed(context_.spec->seed, frame_index, camera.camera_index), &trace);
  for (const SimulatedDetectionTrace& object : trace) {
    if (object.detected) RecordSighting(object.instance_id, camera.X_WC);
  }
  return detections;
}

void FrameMapper::RecordSighting(std::uint32_t instance_id, const Pose& X_WC) {
  ObjectSightings& seen = out_->sightings[instance_id];
  ++seen.frames;
  const SceneObject* object = context_.world->FindObject(instance_id);
  if (!object) return;
  const Eigen::Vector3d to_camera = X_WC.translation() - object->center_W_m;
  seen.bearings_rad.push_back(std::atan2(to_camera.y(), to_camera.x()));
}

}  // namespace vireloc::sim
