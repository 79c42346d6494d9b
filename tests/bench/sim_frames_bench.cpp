// Whole simulated mapping frames per second on the office (scenes/office.yaml) with
// the forward + upward rig (scenarios/rigs/forward_upward.yaml): what a mapping run
// pays per frame before the SDK sees it. A frame is what SensorRig::Capture does —
// every camera rendered (RGB, ids, depth) with its auto-exposure stepping from the
// last frame, then every LiDAR scanned — and SimulatedDetector::Detect on each
// camera's frame. The calls are timed one by one so the split is exact: camera
// capture, LiDAR, detector. As in a mapping run, the cameras settle their exposure
// on the first frame (CaptureSettled, reported apart) and step once per frame after.
//
// The path: 50 frames along the office's central aisle at a mapping run's spacing
// (0.5 m/s at 3 Hz), under the day preset. There is no baseline to divide by: the
// bare-loop ceilings of the parts are sim_camera_bench's and sim_lidar_bench's; this
// bench says what the parts add up to. Medians, one JSON object per line.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/rig/sensor_rig.hpp"
#include "sim/rig/simulated_detector.hpp"
#include "sim/scenario/session/detector_seed.hpp"
#include "sim/world/world.hpp"

namespace {

using vireloc::Pose;
using vireloc::sim::SensorRig;
using vireloc::sim::SimulatedDetector;

constexpr int kFrames = 50;
constexpr std::uint64_t kSeed = 1;
constexpr double kFrameSpacingM = 0.5 / 3.0;  // 0.5 m/s, 3 Hz (the office tours)

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

template <typename T>
T OrDie(vireloc::Result<T> result, const char* what) {
  if (!result.ok()) {
    std::fprintf(stderr, "sim_frames_bench: %s: %s\n", what, result.message().c_str());
    std::exit(1);
  }
  return std::move(result).value();
}

// Down the central aisle, from its west end, facing along it.
Pose PathPose(int frame) { return vireloc::PlanarPose(-10.0 + frame * kFrameSpacingM, 0.0, 0.0); }

struct FrameTimes {
  double camera_ms = 0, lidar_ms = 0, detector_ms = 0;
  double cpu_ms = 0;  // process CPU time of the whole frame (llvmpipe's threads too)
  int detections = 0;
  double total_ms() const { return camera_ms + lidar_ms + detector_ms; }
};

// One mapping frame, the calls Capture makes (cameras in rig order, then LiDARs),
// then the detector on every camera frame.
FrameTimes MapFrame(SensorRig& rig, const SimulatedDetector& detector,
                    const vireloc::render::Lighting& lighting, int frame) {
  FrameTimes times;
  const double cpu_start_ms = vireloc::bench::ProcessCpuMs();
  const Pose X_WB = PathPose(frame);
  std::vector<vireloc::sim::CameraCapture> cameras;
  auto start = Clock::now();
  for (int c = 0; c < rig.camera_count(); ++c) {
    cameras.push_back(OrDie(rig.CaptureCamera(c, X_WB, lighting, kSeed, frame), "camera"));
  }
  times.camera_ms = MsSince(start);
  start = Clock::now();
  for (int l = 0; l < rig.lidar_count(); ++l) OrDie(rig.ScanLidar(l, X_WB, kSeed, frame), "lidar");
  times.lidar_ms = MsSince(start);
  start = Clock::now();
  for (const vireloc::sim::CameraCapture& camera : cameras) {
    const auto pinhole = rig.config().cameras[camera.camera_index].Pinhole();
    const std::uint64_t seed = vireloc::sim::DetectorSeed(kSeed, frame, camera.camera_index);
    const auto found =
        detector.Detect(camera.frame, pinhole, camera.camera_index, frame / 3.0, seed);
    times.detections += static_cast<int>(found.size());
  }
  times.detector_ms = MsSince(start);
  times.cpu_ms = vireloc::bench::ProcessCpuMs() - cpu_start_ms;
  return times;
}

std::string MedianOf(const std::vector<FrameTimes>& frames, double (*field)(const FrameTimes&)) {
  std::vector<double> values;
  for (const FrameTimes& f : frames) values.push_back(field(f));
  return std::to_string(vireloc::bench::Median(values));
}

}  // namespace

int main() {
  const std::string source = VIRELOC_SOURCE_DIR;
  const auto world = OrDie(vireloc::sim::World::Load(source + "/scenes/office.yaml"), "office");
  auto rig_config =
      OrDie(vireloc::sim::LoadRigConfig(source + "/scenarios/rigs/forward_upward.yaml"), "rig");
  SensorRig rig = OrDie(SensorRig::Create(rig_config, world.geometry()), "sensor rig");
  const SimulatedDetector detector =
      OrDie(SimulatedDetector::Create(vireloc::sim::SimulatedDetectorOptions{}, world), "detector");
  const vireloc::render::Lighting lighting = world.Lighting(vireloc::sim::LightingSpec{});

  auto start = Clock::now();
  const double cpu_start_ms = vireloc::bench::ProcessCpuMs();
  OrDie(rig.CaptureSettled(PathPose(0), lighting, kSeed, 0), "first frame");
  const double settle_ms = MsSince(start);
  const double settle_cpu_ms = vireloc::bench::ProcessCpuMs() - cpu_start_ms;

  std::vector<FrameTimes> frames;
  int detections = 0;
  for (int frame = 1; frame <= kFrames; ++frame) {
    frames.push_back(MapFrame(rig, detector, lighting, frame));
    detections += frames.back().detections;
  }
  std::vector<double> totals;
  for (const FrameTimes& f : frames) totals.push_back(f.total_ms());
  const double frame_ms = vireloc::bench::Median(totals);

  vireloc::bench::PrintJson(
      "sim_frames_per_s", 1000.0 / frame_ms,
      "\"scene\": \"office\", \"rig\": \"forward_upward\", \"cameras\": " +
          std::to_string(rig.camera_count()) + ", \"lidars\": " +
          std::to_string(rig.lidar_count()) + ", \"frames\": " + std::to_string(kFrames) +
          ", \"median_frame_ms\": " + std::to_string(frame_ms) + ", \"median_frame_cpu_ms\": " +
          MedianOf(frames, [](const FrameTimes& f) { return f.cpu_ms; }) +
          ", \"median_ms\": {\"camera_capture\": " +
          MedianOf(frames, [](const FrameTimes& f) { return f.camera_ms; }) +
          ", \"lidar\": " + MedianOf(frames, [](const FrameTimes& f) { return f.lidar_ms; }) +
          ", \"detector\": " + MedianOf(frames, [](const FrameTimes& f) { return f.detector_ms; }) +
          "}, \"mean_detections_per_frame\": " + std::to_string(double(detections) / kFrames) +
          ", \"first_frame_settled_ms\": " + std::to_string(settle_ms) +
          ", \"first_frame_settled_cpu_ms\": " + std::to_string(settle_cpu_ms));
  return 0;
}
