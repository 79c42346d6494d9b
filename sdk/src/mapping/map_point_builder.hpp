// The Mapper's map points: each new keyframe triangulated against the most recent
// earlier keyframes of its camera that stand far enough apart and look the same way
// (MapPointOptions), the points kept per keyframe feature (points/point_landmarks.hpp)
// and stored in the map's "LMKS" section on Save.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "points/landmark_triangulation.hpp"
#include "points/point_landmarks.hpp"
#include "vireloc/mapper.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::internal {

class MapPointBuilder {
 public:
  // Continues the points of `map` (its LMKS section; none is an empty start). Fails on a
  // damaged section.
  static Result<MapPointBuilder> Open(const VisualMap& map, const MapPointOptions& options);

  // Triangulates keyframe `id` of `map` (taken by `camera`) against its partners.
  Status AddKeyframe(const VisualMap& map, std::uint32_t id, const CameraInfo& camera);

  // Writes the points into the map's section (VisualMap::Save writes them).
  Status Store(VisualMap& map) const;

  std::size_t point_count() const { return landmarks_.point_count(); }

 private:
  struct KeyframeCamera {
    std::uint32_t id = 0;
    Pose X_WC = Pose::Identity();
  };
  std::vector<std::uint32_t> Partners(const Pose& X_WC, int camera_id) const;
  Result<PosedFeatures> Posed(const VisualMap& map, std::uint32_t id, const Pose& X_WC,
                              const CameraIntrinsics& intrinsics, OrbFeatures* storage) const;

  MapPointOptions options_;
  TriangulationOptions triangulation_;
  PointLandmarks landmarks_;
  std::map<int, std::vector<KeyframeCamera>> keyframes_by_camera_;  // in id order
};

}  // namespace vireloc::internal
