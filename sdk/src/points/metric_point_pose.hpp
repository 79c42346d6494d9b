// A metric robot pose from one query image matched to map points, with each point's
// uncertainty taken into account. A map point triangulated from keyframes along a path
// is known well across its keyframes' rays and poorly along them (depth); seen from a
// robot beside the path, that depth error moves it across the image. So every residual
// is whitened by the pixel noise plus the point's sigma as the candidate camera would
// see it (sigma x sin(angle between the keyframe's ray and the query's) / distance):
// seen along the keyframe's own ray a point is as sharp as its pixel, seen from the side
// it may be blurred by metres. Unweighted, the imprecise points agree best with the
// keyframe's own pose and PnP lands there (measured in the office, issue 19).
//
// RANSAC over AP3P minimal samples (fixed seed: deterministic), scored by whitened
// inliers (<= max_reprojection_px in pixel-noise units), then Gauss-Newton on the
// whitened inlier residuals; the covariance is the Gauss-Newton one. The result must be a
// ground robot's pose: upright, at the height of the keyframe it was matched to.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"

namespace vireloc::internal {

struct MetricPoseOptions {
  int min_inliers = 15;
  double pixel_sigma_px = 1.0;       // a feature's position noise
  double max_reprojection_px = 3.0;  // inlier: whitened residual <= this / pixel_sigma_px
  int ransac_iterations = 300;       // at most; fewer once the best sample is clear
  double max_tilt_deg = 15.0;        // base z axis against W's: a ground robot stands upright
  double max_height_offset_m = 1.0;  // base height against the matched keyframe's
  // Floors of the covariance's standard deviations: the reprojection errors alone know
  // nothing of the SLAM poses' error.
  double min_position_sigma_m = 0.05;
  double min_angle_sigma_deg = 0.5;
};

struct PointCorrespondence {
  Eigen::Vector2d normalized;  // the query feature's ray, undistorted
  Eigen::Vector3d p_W;         // the map point it matched
  double sigma_m = 0;          // the map point's standard deviation, worst axis
  // Where the point was triangulated from (a keyframe camera centre): its uncertainty
  // lies along the ray from there.
  Eigen::Vector3d seen_from_W = Eigen::Vector3d::Zero();
};

struct MetricPose {
  Pose X_WB = Pose::Identity();
  int inliers = 0;
  int correspondences = 0;
  double rms_px = 0;  // of the inliers' whitened residuals, in pixel-noise units
  // In (x, y, z, roll, pitch, yaw), perturbations about W's axes at the base origin.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

// Why X_WB cannot be a ground robot's pose on the floor the reference (a keyframe's
// X_WB) stands on -- not finite, tilted more than max_tilt_deg, or farther than
// max_height_offset_m above or below it -- or "" when it can.
std::string NotAGroundRobotPose(const Pose& X_WB, const Pose& reference_X_WB, double max_tilt_deg,
                                double max_height_offset_m);

// The pose of the base (camera mounted at X_BC, focal length focal_px for the pixel
// thresholds); nullopt with `why` filled when too few correspondences or inliers, or the
// pose is not a ground robot's (reference_X_WB: the keyframe the query matched).
std::optional<MetricPose> SolveMetricPose(const std::vector<PointCorrespondence>& correspondences,
                                          const Pose& X_BC, double focal_px,
                                          const Pose& reference_X_WB,
                                          const MetricPoseOptions& options, std::string* why);

}  // namespace vireloc::internal
