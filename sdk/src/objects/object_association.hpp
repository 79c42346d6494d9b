// Per-camera data association of a frame's detections with object candidates: label
// must match; the affinity is the best of the IoU with the candidate's last box in
// this camera (if seen within a few frames) and the IoU with its projected ellipsoid
// (once reconstructed). The Hungarian method picks the assignment of least total
// (1 - IoU); pairs below the minimum IoU are never assigned. The last box needs the
// higher minimum: objects of one label stand side by side (desks in a row), and a
// loose last-box gate lets a track hop to the neighbour when its own object is
// missed for a frame, while the projected ellipsoid already knows where it is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vireloc/detection.hpp"

namespace vireloc::internal {

struct AssociationCandidate {
  std::string label;
  std::optional<BoxPx> last_box;       // this camera's last box, when recent
  std::optional<BoxPx> projected_box;  // the ellipsoid's image box, clipped to the image
};

// For each detection, the index of its candidate, or -1 (a new object). A last box
// counts from `min_last_box_iou`, a projected ellipsoid from `min_projected_iou`.
std::vector<int> AssociateDetections(const std::vector<Detection>& detections,
                                     const std::vector<AssociationCandidate>& candidates,
                                     double min_last_box_iou, double min_projected_iou);

}  // namespace vireloc::internal
