// SimulatedDetector: the simulator's stand-in for a YOLO network. It reads the exact
// instance-id pass of a rendered camera frame (ground truth: allowed on the sensor
// side only, the SDK never sees it) and reports labelled boxes of the visible
// detectable objects, erring the way a real detector errs:
//   - objects with too few visible pixels are never found; misses grow with occlusion
//     (visible pixels vs the object's expected full image area from its size and
//     depth) and with distance;
//   - the rendered image decides too: the object's brightness, its colour contrast with
//     its surroundings and the pixel noise in the box region (estimated from the
//     image, as the robot's own image would show it) give an image quality that drives
//     the detection probability, the box noise, the label confusions and the
//     confidence, so darkness, sensor noise at high gain and glare hurt as they do in
//     reality;
//   - box edges err in proportion to the box's size (plus a pixel floor), more for
//     occluded objects, and most at an edge an occluder or the image border cuts, where
//     the detector guesses the hidden extent (the box reaches into the hidden part);
//   - labels are confused within groups of look-alike classes (label_confusion.hpp),
//     more often for small, occluded or badly lit objects;
//   - false positives sit on real non-detectable structure, a poster taken for a
//     whiteboard or TV, a pillar for a person or cabinet (structure_false_positives.hpp),
//     plus a few random rectangles, all with weaker confidence than true detections;
//   - confidence falls with image quality, occlusion, small size, box error (IoU)
//     and a confused label, so a threshold on it keeps the better detections.
//
// Calibration, against published figures (all approximate):
//   - Boxes are scored against the box of the visible pixels, the COCO convention. A
//     clear 100 x 80 px object gets a mean IoU of about 0.81, a 30 x 30 px one about
//     0.73 (box_noise_fraction 0.05 of the side per edge plus box_noise_px; measured in
//     tests/sim/rig/simulated_detector_statistics_test.cpp). COCO-trained detectors'
//     true positives are well above the 0.5 match threshold but far from exact:
//     YOLOv3-608 reaches 57.9 AP at IoU 0.5 and 34.4 at 0.75 (Redmon & Farhadi 2018),
//     so many of its matches have IoU below 0.75, and small objects fare worst (18.3
//     AP small vs 41.9 large, same source), which the pixel floor reproduces.
//   - Error types follow TIDE (Bolya et al. 2020: classification, localization, both,
//     duplicate, background, missed; foreground IoU 0.5, background IoU 0.1) and
//     Hoiem et al. 2012 ("Diagnosing error in object detectors": localization error,
//     confusion with similar classes, with other classes, with background; detectors
//     suffer most from occlusion, truncation and small size). Confusions here are with
//     similar classes only, and background errors sit on object-like structure.
//   - Image degradation: detectors keep about half of their clean performance under
//     common corruptions such as noise, blur and low light (COCO-C, Michaelis et al.
//     2019), hence the quality terms. The gains on confusion and confidence, and the
//     confusion rates themselves, are estimates, not published figures.
//
// All randomness comes from the seed passed per call (derive it from the scenario
// seed, the frame index and the camera's stream: sensor_seeds.hpp): each object and
// the false positives draw from their own generator seeded from it, so one frame
// always gives the same detections and one object's draws never shift another's.
// Const methods are thread-safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "renderers/common/camera_frame.hpp"
#include "sim/rig/label_confusion.hpp"
#include "sim/rig/structure_false_positives.hpp"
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

  // Box error. Each edge of the visible-pixel box moves by a Gaussian of std dev
  //   (box_noise_px + box_noise_fraction x side) x (1 + 2 (1 - quality))
  //     x (1 + occluded_box_noise_gain x occlusion) [x hidden_edge_noise_gain at a cut edge]
  // (side: the box's width for the left and right edges, its height for the others; a
  // cut edge runs along a nearer instance or the image border), and an edge along an
  // occluder also reaches outward by |N(0, 1)| x hidden_extent_fraction x occlusion x side.
  double box_noise_px = 1.5;             // the size-independent part, px
  double box_noise_fraction = 0.05;      // the part proportional to the box's side
  double occluded_box_noise_gain = 1.0;  // every edge's std dev grows by this at full occlusion
  double hidden_edge_noise_gain = 1.5;   // a cut edge's std dev is this times the others'
  double hidden_extent_fraction = 0.15;  // reach into the hidden part, see above
  // Objects with sqrt(visible px) below this count as small, the more so the smaller
  // (COCO's medium/large boundary is 96 px): they are confused more and trusted less.
  double small_object_side_px = 96.0;

  // Label confusion: an object of a grouped label is reported as a look-alike with
  // probability min(max_confusion_probability, rate x confusion_scale x
  //   (1 + confusion_quality_gain (1 - quality) + confusion_occlusion_gain occlusion
  //      + confusion_small_gain smallness)),
  // smallness = clamp(1 - sqrt(visible px) / small_object_side_px, 0, 1).
  std::vector<ConfusionGroup> confusion = DefaultConfusionGroups();
  double confusion_scale = 1.0;  // 0: labels are always right
  double confusion_quality_gain = 1.0;
  double confusion_occlusion_gain = 1.0;
  double confusion_small_gain = 1.0;
  double max_confusion_probability = 0.5;

  // False positives: a Poisson count per frame, most on object-like structure.
  double false_positive_rate = 0.05;           // expected count per frame
  double random_false_positive_share = 0.2;    // ... of which random rectangles anywhere
  double false_positive_max_confidence = 0.6;  // uniform in [min_confidence, this]

  // Confidence of a true detection: base_confidence x (0.4 + 0.6 quality)
  //   x (1 - 0.5 occlusion) x (1 - small_confidence_loss smallness)
  //   x (1 - iou_confidence_weight (1 - clamp((IoU - 0.4) / 0.5, 0, 1)))
  //   [x confused_confidence_factor] + N(0, confidence_noise).
  double base_confidence = 0.9;        // a clear unoccluded object
  double confidence_noise = 0.05;      // std dev
  double min_confidence = 0.25;        // the detector's own threshold: weaker is dropped
  double small_confidence_loss = 0.3;
  double iou_confidence_weight = 0.25;
  double confused_confidence_factor = 0.85;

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
  // What the detector drew for the object; box, iou, confidence and reported_label are
  // also filled when it was not detected (what it would have reported).
  std::string label;           // the object's true label
  std::string reported_label;  // differs from `label` when confused
  BoxPx visible_box;           // the box of its visible pixels: the truth boxes are scored on
  BoxPx box;                   // the reported box, clipped to the image
  double iou = 0.0;            // IoU(box, visible_box)
  double confidence = 0.0;
  double confusion_probability = 0.0;
  bool truncated = false;  // the image border cuts it
  int occluded_edges = 0;  // box edges along a nearer instance (0-4)
};

class SimulatedDetector {
 public:
  // `objects`: the detectable instance ids; every other id is background. `structure`:
  // the kind (World label: poster, pillar, wall ...) of background ids, for the false
  // positives (structure_false_positives.hpp); ids in neither map are structure of no
  // known kind.
  static Result<SimulatedDetector> Create(const SimulatedDetectorOptions& options,
                                          std::map<std::uint32_t, DetectableObject> objects,
                                          std::map<std::uint32_t, std::string> structure = {});
  // Every object the world marks detectable, with its label and size; every other
  // instance is structure of its label's kind.
  static Result<SimulatedDetector> Create(const SimulatedDetectorOptions& options,
                                          const World& world);

  // Detections of one frame of camera `camera_id` (box pixels as vireloc::BoxPx).
  // `trace`, when given, receives one entry per visible detectable object (false
  // positives have none). A frame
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
                    std::map<std::uint32_t, DetectableObject> objects,
                    std::map<std::uint32_t, std::string> structure);
  SimulatedDetectorOptions options_;
  std::map<std::uint32_t, DetectableObject> objects_;
  std::vector<int> slot_of_id_;      // instance id -> index in ids_, -1 = background
  std::vector<std::uint32_t> ids_;   // detectable ids, ascending
  LabelConfusion confusion_;
  StructureFalsePositives false_positives_;
};

}  // namespace vireloc::sim
