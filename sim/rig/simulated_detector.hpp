// SimulatedDetector: the simulator's stand-in for a YOLO network. It reads the exact
// instance-id pass of a rendered camera frame (ground truth: allowed on the sensor
// side only, the SDK never sees it) and reports labelled boxes of the visible
// detectable objects, degraded the way a real detector degrades:
//   - objects with too few visible pixels are never found;
//   - misses grow with occlusion (visible pixels vs the object's expected full image
//     area from its size and depth) and with distance;
//   - the rendered image decides too: the object's brightness, its colour contrast with
//     its surroundings and the pixel noise in the box region (estimated from the
//     image, as the robot's own image would show it) drive the detection
//     probability, the box noise and the confidence, so darkness, sensor noise at
//     high gain and glare hurt as they do in reality;
//   - false positives appear at a rate, with random labels, boxes and low confidence.
// All randomness comes from the seed passed per call (derive it from the scenario
// seed, the frame index and the camera's stream: sensor_seeds.hpp), so one frame
// always gives the same detections. Const methods are thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "renderers/common/camera_frame.hpp"
#include "vireloc/detection.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

class World;

struct SimulatedDetectorOptions {
  double min_visible_px = 120.0;       // fewer visible pixels: never detected
  double miss_rate = 0.03;             // misses of a clear, close, unoccluded object
  double occlusion_miss_gain = 0.9;    // added miss probability at full occlusion
  double miss_start_distance_m = 6.0;  // misses start growing beyond this depth
  double miss_per_m = 0.08;            // ... by this much per metre
  double box_noise_px = 1.5;           // std dev per box edge at good image quality
  double false_positive_rate = 0.05;   // expected count (Poisson)
  double base_confidence = 0.9;        // a clear unoccluded object
  double confidence_noise = 0.05;      // std dev
  double min_confidence = 0.25;        // the detector's own threshold: weaker is dropped
  double dark_luma = 45.0;             // object luma (0-255) below which quality falls
  double black_luma = 6.0;             // ... to zero here
  double saturated_luma = 250.0;       // a pixel this bright is blown out (glare)
  double good_contrast = 25.0;         // colour difference (luma and chroma, levels) with
                                       // the surroundings, plus texture, for full quality
  // Pixel noise (sigma in levels, estimated from the object's own pixels) at which
  // quality halves. Detectors lose about half their AP under Gaussian noise of
  // sigma ~0.15 (COCO-C, Michaelis et al. 2019): ~35 levels.
  double noise_half_quality = 35.0;
};

// Range checks; the message names the field, the value and the rule.
Status Validate(const SimulatedDetectorOptions& options);

// What the detector knows of an instance id (from World::objects()).
struct DetectableObject {
  std::string label;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // box extents; zero = unknown
};

// Per-detection diagnostics (why it was found or not), for reports and tests.
struct SimulatedDetectionTrace {
  std::uint32_t instance_id = 0;
  int visible_px = 0;
  double depth_m = 0.0;
  double occlusion = 0.0;  // 0 = fully visible, 1 = hidden
  double quality = 0.0;    // image quality in [0, 1] (brightness x contrast x glare x noise)
  double noise_levels = 0.0;  // estimated pixel noise sigma per channel in the object, levels
  double detect_probability = 0.0;
  bool detected = false;
};

class SimulatedDetector {
 public:
  // `objects`: the detectable instance ids; every other id is background.
  static Result<SimulatedDetector> Create(const SimulatedDetectorOptions& options,
                                          std::map<std::uint32_t, DetectableObject> objects);
  // Every object the world marks detectable, with its label and size.
  static Result<SimulatedDetector> Create(const SimulatedDetectorOptions& options,
                                          const World& world);

  // Detections of one frame of camera `camera_id` (box pixels as vireloc::BoxPx).
  // `trace`, when given, receives one entry per visible detectable object. A frame
  // without RGB (SensorRig::CaptureCameraIdsAndDepth) skips the image terms (quality
  // 1): lighting then has no effect, so lighting studies must capture RGB. Buffers of
  // the wrong size give no detections.
  std::vector<Detection> Detect(const render::CameraFrame& frame,
                                const render::PinholeModel& camera, int camera_id,
                                double timestamp_s, std::uint64_t seed,
                                std::vector<SimulatedDetectionTrace>* trace = nullptr) const;

  const SimulatedDetectorOptions& options() const { return options_; }

 private:
  SimulatedDetector(SimulatedDetectorOptions options,
                    std::map<std::uint32_t, DetectableObject> objects);
  SimulatedDetectorOptions options_;
  std::map<std::uint32_t, DetectableObject> objects_;
  std::vector<std::string> labels_;  // distinct labels, sorted: false positives draw from them
  std::vector<int> slot_of_id_;      // instance id -> index in ids_, -1 = background
  std::vector<std::uint32_t> ids_;   // detectable ids, ascending
};

}  // namespace vireloc::sim
