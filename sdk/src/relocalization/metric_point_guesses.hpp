// Metric point guesses: one camera's point guesses (keyframes and their recorded poses)
// turned into solved robot poses where the geometry allows (MetricPointOptions states
// the rule), by one of two methods:
//  - PnP against the map points of the matched keyframe and its matched neighbours
//    within 3 m (points/metric_point_pose.hpp);
//  - else, with `resection`, from the keyframe rays (points/keyframe_resection.hpp): the
//    essential matrix with each matched keyframe that has a matched neighbour, the rays
//    of those agreeing on the orientation intersected.
// Either result must be a ground robot's pose (upright, at the keyframe's height).
#pragma once

#include <vector>

#include "points/keyframe_resection.hpp"
#include "points/metric_point_pose.hpp"
#include "points/point_landmarks.hpp"
#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

class MetricPointSolver {
 public:
  MetricPointSolver(const VisualMap& map, const PointLandmarks& landmarks,
                    const MetricPointOptions& options);

  // guesses[i] (made from found[i]) becomes metric when a method qualifies.
  void Solve(const CameraImage& view, const OrbFeatures& query,
             const std::vector<PointGuess>& found, std::vector<PoseGuess>* guesses) const;

 private:
  struct Query;
  bool SolvePnp(const Query& query, const std::vector<PointGuess>& found, std::size_t anchor,
                PoseGuess* guess) const;
  std::vector<std::optional<KeyframeBearing>> Bearings(const Query& query,
                                                       const std::vector<PointGuess>& found) const;

  const VisualMap& map_;
  const PointLandmarks& landmarks_;
  MetricPointOptions options_;
  MetricPoseOptions pnp_;
  ResectionOptions resection_;
};

}  // namespace vireloc::internal
