// ObjectRelocalizer: pose guesses from object detections against an ObjectMap (the
// paper's object-feature relocalization). Detections are matched to map objects by
// label; every triple of label-consistent detection/object pairs gives up to four
// camera poses by P3P on box centres vs ellipsoid centres; solutions with an object
// behind the camera are dropped; each pose is scored by the IoU between the boxes of
// the projected ellipsoids and the detections (mean over detections of 1 - best IoU
// with a same-label object: 0 is perfect, lower is better). The best poses are then
// refined on the box bounds of the projected ellipsoids, which also removes the bias
// of P3P on box centres (a projected ellipse's centre is not the image of the
// ellipsoid's centre). Relocalize() is const and may run from several threads at
// once on one instance.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vireloc/detection.hpp"
#include "vireloc/image.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc {

struct ObjectRelocalizerOptions {
  double min_confidence = 0.3;       // weaker detections are not used
  double inlier_iou = 0.2;           // a detection counts as explained at this IoU
  double max_depth_m = 30.0;         // objects farther from the camera are implausible
  double depth_tolerance = 0.5;      // relative slack of the box-size depth prior
  int max_triples = 400;             // P3P calls at most (cheap pair checks prune first)
  // Early stop (RANSAC-like): once a pose explains at least good_inlier_fraction of
  // the detections with a score <= good_score, only triples_after_good more triples
  // are tried (in plausibility order), to catch a still better pose.
  double good_score = 0.35;
  double good_inlier_fraction = 0.75;
  int triples_after_good = 40;
  int refine_top = 3;                // hypotheses refined with Ceres
  int max_hypotheses = 10;           // returned, best first
  double duplicate_distance_m = 0.3;   // hypotheses closer than this and
  double duplicate_angle_deg = 5.0;    // this are the same guess: the better one stays
  double border_margin_px = 2.0;     // box edges this close to the image edge are cut
  // A ground robot (the 2D SLAM case): the base stands upright on the map's floor,
  // z = 0. P3P poses whose base is more than max_base_height_m off the floor or tilted
  // more than max_base_tilt_deg are dropped, the rest are set upright on the floor
  // before scoring, and refinement fits x, y and yaw only. Off for uneven ground.
  // Three unknowns then need only two objects: with two usable detections, or when no
  // triple gives a pose, pairs of objects are solved on the floor as well.
  bool planar_base = false;
  double max_base_height_m = 0.3;
  double max_base_tilt_deg = 10.0;
  // The detected objects stand on the floor (ObjectMapperOptions::objects_on_floor):
  // the lower foot in the image is the nearer object, and the refinement leaves out
  // box edges a nearer detection may have drawn, as the mapper does.
  bool objects_on_floor = false;
};

Status Validate(const ObjectRelocalizerOptions& options);

struct ObjectMatch {
  int detection_index = 0;  // into the Relocalize() input
  int object_id = 0;        // MapObject::id
  double iou = 0.0;         // of the detection and the projected object's box
};

struct ObjectPoseHypothesis {
  Pose X_WB = Pose::Identity();  // the robot base, through the camera's X_BC
  Pose X_WC = Pose::Identity();  // the camera
  double score = 1.0;            // mean over detections of (1 - IoU); lower is better
  int inlier_count = 0;          // detections explained at IoU >= inlier_iou
  std::vector<ObjectMatch> matches;  // the best same-label object for each inlier
  bool refined = false;          // went through the box-bound refinement
};

struct ObjectRelocalization {
  std::vector<ObjectPoseHypothesis> hypotheses;  // best (lowest score) first; may be empty
  int usable_detections = 0;                     // see CountUsable
  int triples_feasible = 0;   // label-consistent triples passing the depth/pair checks
  int triples_tried = 0;      // P3P calls
  int pairs_tried = 0;        // two-object planar solves (planar_base, no triple fitting)
  int poses_scored = 0;       // P3P / pair solutions in front of the camera that were scored
  std::string note;           // why nothing was found, when hypotheses is empty
};

class ObjectRelocalizer {
 public:
  // Fails on invalid options. The map is copied.
  static Result<std::unique_ptr<ObjectRelocalizer>> Create(
      const ObjectMap& map, const ObjectRelocalizerOptions& options = {});
  ~ObjectRelocalizer();

  // Pose guesses for one image of `camera`. Errors (status, not a crash) on invalid
  // intrinsics, or when fewer than 3 usable detections (2 with planar_base) have a
  // same-label map object (distinct objects): the message says how many there were.
  // Finding no consistent pose is not an error: the result then has no hypotheses and
  // says why in `note`.
  Result<ObjectRelocalization> Relocalize(const CameraInfo& camera,
                                          const std::vector<Detection>& detections) const;

  // How many of `detections` Relocalize would use: confident, with a valid box and a
  // label the map holds. Known also when there are too few for a pose.
  int CountUsable(const std::vector<Detection>& detections) const;

 private:
  struct Impl;
  explicit ObjectRelocalizer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc
