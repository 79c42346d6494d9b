// The visual check of a pose the LiDAR localizer accepted: at that pose, the map points
// of the nearest keyframes of the camera (their features triangulated while mapping,
// point_landmarks.hpp) must find their features in the current image near where they
// project. At the right pose a good share of them does; at an alias the LiDAR cannot
// tell from the right place (the same corridor 4 m on, the next identical room) the
// walls look different and hardly any does. Each keyframe is judged on its own (its
// points are distinct features; points of several keyframes overlap), and the camera by
// the keyframe that agrees best (CameraCheck: its counts and its own verdict).
#pragma once

#include <vector>

#include "points/point_landmarks.hpp"
#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

// The evidence of one camera at one pose. `query` are the image's ORB features.
CameraCheck CheckCameraPose(const VisualMap& map, const PointLandmarks& landmarks,
                            const CameraImage& view, const OrbFeatures& query, const Pose& X_WB,
                            const VisualCheckOptions& options);

// The points of the cameras with evidence (verdict not unknown), pooled.
struct PooledEvidence {
  int matched = 0;
  int predicted = 0;
};
PooledEvidence Pool(const std::vector<CameraCheck>& cameras);

// The verdict over cameras (VisualCheckOptions): the matched share of the pooled points;
// unknown when no camera has evidence.
PoseCheckVerdict CombineCameraChecks(const std::vector<CameraCheck>& cameras,
                                     const VisualCheckOptions& options);

}  // namespace vireloc::internal
