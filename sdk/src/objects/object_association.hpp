// Per-camera data association of a frame's detections with object candidates: label
// must match; the affinity is the IoU with the candidate's last box in this camera (if
// seen within a few frames) or with where its 3D estimate projects, whichever is
// higher, except that a candidate with a 3D estimate takes only detections that
// overlap its projection. The Hungarian method picks the assignment of least total
// (1 - IoU); pairs below the minimum IoU are never assigned. The last box needs the
// higher minimum: objects of one label stand side by side (desks in a row), and a
// loose last-box gate lets a track hop to the neighbour when its own object is
// missed for a frame, while the projected estimate already knows where it is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vireloc/detection.hpp"

namespace vireloc::internal {

struct AssociationCandidate {
  std::string label;
  std::optional<BoxPx> last_box;       // this camera's last box, when recent
  std::optional<BoxPx> projected_box;  // the 3D estimate's image box, clipped to the image
  // The candidate has a 3D estimate (a fitted ellipsoid, or a provisional sphere): then
  // a detection must agree with where it projects, and the last box alone never
  // carries it. Otherwise, when the object leaves the view or is missed, the track
  // hops to a like object that steps into its last box (the desk behind it).
  bool has_3d_estimate = false;
};

// For each detection, the index of its candidate, or -1 (a new object). A last box
// counts from `min_last_box_iou`, a projected estimate from `min_projected_iou`; with
// a 3D estimate, the projected IoU must pass for the last box to count.
// `compatible`, when not empty, is detections x candidates: false pairs are never
// assigned (a geometric gate the caller knows, such as where the objects stand).
std::vector<int> AssociateDetections(const std::vector<Detection>& detections,
                                     const std::vector<AssociationCandidate>& candidates,
                                     double min_last_box_iou, double min_projected_iou,
                                     const std::vector<std::vector<bool>>& compatible = {});

}  // namespace vireloc::internal
