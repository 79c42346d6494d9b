// The objects of earlier mapping sessions while a new one runs (Mapper::Open): which
// of them each camera image should show and whether a detection shows it, and at the
// end the merge of the earlier objects with this session's (ObjectUpdateOptions).
// Which of this session's objects is an earlier one is decided first by the images (the
// object's detections fell where the earlier object projects), then in 3D (the centres
// close): fits of one object from two sessions differ by the reconstruction error of
// both, often more than the object's size, while its detections land on the same spot.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "vireloc/detection.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/image.hpp"
#include "vireloc/mapper.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc::internal {

class EarlierObjects {
 public:
  EarlierObjects() = default;
  EarlierObjects(ObjectMap objects, const ObjectUpdateOptions& options, double min_confidence,
                 double border_margin_px);

  // The robot's grid for the line of sight; without one, only the range limits it. Kept
  // only when there are earlier objects to look at (a grid can be tens of MB).
  void SetGrid(const GridMap& grid) {
    if (!objects_.empty()) grid_ = grid;
  }

  // One camera image and its detections (as detected: boxes are undistorted here), with
  // the object track this session's ObjectMapper put each in (-1: none). A detection
  // that sees an earlier object is a vote that its track is that object.
  void Observe(const CameraInfo& camera, const Pose& X_WB, const std::vector<Detection>& detections,
               const std::vector<int>& track_ids);

  // The map after this session: earlier objects kept, re-estimated or retired, and
  // this session's new objects (ids past the earlier ones). `updates` (may be null)
  // gets one entry per earlier object.
  ObjectMap Merge(const ObjectMap& added, std::vector<EarlierObjectUpdate>* updates) const;

  const ObjectMap& objects() const { return objects_; }

 private:
  bool Expected(const MapObject& object, const CameraInfo& camera, const Pose& X_WC,
                BoxPx* projected) const;
  bool InLineOfSight(const MapObject& object, const Pose& X_WC) const;

  ObjectMap objects_;
  ObjectUpdateOptions options_;
  double min_confidence_ = 0;
  double border_margin_px_ = 0;
  std::optional<GridMap> grid_;
  // The earlier object `added` is, by the votes of its track's detections, or -1.
  int VotedFor(const MapObject& added) const;

  std::vector<int> expected_, seen_;  // per earlier object, in objects_ order
  std::map<int, std::map<int, int>> votes_;  // track id -> earlier object index -> detections
};

}  // namespace vireloc::internal
