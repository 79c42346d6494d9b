// A metric camera pose from the query's ORB matches to several keyframes, without map
// points: each matched keyframe gives, by the essential matrix (five-point RANSAC, then
// the cheirality check: OpenCV's findEssentialMat and recoverPose), the query camera's
// orientation and the direction from the keyframe's camera centre towards the query's;
// the rays of keyframes that agree on the orientation intersect at the query camera.
// It needs only what keyframe poses know well -- directions: the depth of what a camera
// driving forward sees ahead is poorly known (landmark_triangulation.hpp), the bearing
// from a keyframe to the robot beside the path is not.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"

namespace vireloc::internal {

struct ResectionOptions {
  int min_inliers = 15;          // essential-matrix inliers for a keyframe to count
  double max_epipolar_px = 1.5;  // RANSAC threshold (Sampson distance)
  // Enough at half inliers (0.999 confidence needs 218 five-point samples); OpenCV's
  // default 1000 cost ~10 ms a keyframe.
  int ransac_iterations = 220;
  // Below this median parallax between the derotated rays the direction is noise: the
  // query stands at the keyframe (or sees only far things); its position is the
  // keyframe's, its orientation the essential matrix's.
  double min_parallax_deg = 1.0;
  double max_rotation_disagreement_deg = 3.0;  // keyframes agreeing on the query's orientation
  double min_ray_angle_deg = 5.0;              // two rays this far apart fix a position
  double max_ray_distance_m = 0.25;            // the intersection's distance to each ray
};

// What one keyframe says of the query camera.
struct KeyframeBearing {
  Pose X_WK = Pose::Identity();                           // the keyframe camera
  Eigen::Matrix3d R_WQ = Eigen::Matrix3d::Identity();     // the query camera's orientation
  Eigen::Vector3d direction_W = Eigen::Vector3d::Zero();  // unit, keyframe centre -> query
  int inliers = 0;
  double parallax_deg = 0;  // median over the inliers
  bool has_direction() const { return direction_W.squaredNorm() > 0; }
};

// From matched rays (normalized image coordinates, index i of one goes with i of the
// other). nullopt with `why` when too few matches or inliers.
std::optional<KeyframeBearing> EstimateBearing(const std::vector<Eigen::Vector2d>& keyframe_rays,
                                               const std::vector<Eigen::Vector2d>& query_rays,
                                               const Pose& X_WK, double focal_px,
                                               const ResectionOptions& options, std::string* why);

struct Resection {
  Pose X_WQ = Pose::Identity();
  int rays = 0;     // keyframe rays intersected (0: the query stands at the keyframe)
  int inliers = 0;  // of the anchor keyframe
};

// The query camera's pose for `anchor` (an index into `bearings`), with the other
// keyframes that agree on the orientation; nullopt with `why` when no agreeing ray
// crosses the anchor's at min_ray_angle_deg and the anchor has a direction.
std::optional<Resection> Resect(const std::vector<KeyframeBearing>& bearings, std::size_t anchor,
                                const ResectionOptions& options, std::string* why);

}  // namespace vireloc::internal
