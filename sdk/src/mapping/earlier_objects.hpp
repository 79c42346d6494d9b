// The objects of earlier mapping sessions while a new one runs (Mapper::Open): which
// of them each camera image should show and whether a detection shows it, and at the
// end the merge of the earlier objects with this session's (ObjectUpdateOptions).
#pragma once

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

  // The robot's grid for the line of sight; without one, only the range limits it.
  void SetGrid(const GridMap& grid) { grid_ = grid; }

  // One camera image and its detections (as detected: boxes are undistorted here).
  void Observe(const CameraInfo& camera, const Pose& X_WB,
               const std::vector<Detection>& detections);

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
  std::vector<int> expected_, seen_;  // per earlier object, in objects_ order
};

}  // namespace vireloc::internal
