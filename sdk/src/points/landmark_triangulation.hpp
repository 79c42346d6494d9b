// Map points from several keyframes of one camera: a new keyframe's features are
// matched to each partner keyframe under the epipolar constraint the SLAM poses give
// (no vocabulary: exhaustively along the epipolar band), the matches of one feature
// across partners form a track, and each track is triangulated from all its views
// (linear, N rays) and kept only when it has enough views and parallax and reprojects
// within the feature's pyramid-scaled pixel noise, in front of the camera, in every view
// (ORB-SLAM's checks for new map points), and only when its position is known well: its
// standard deviation (largest axis, from the rays' geometry and the pixel noise) at most
// a fraction of its depth. A depth error lies along the keyframe's own ray, so it
// reprojects perfectly into the keyframe, and PnP from such points drifts back to the
// keyframe's pose when the robot stands beside the mapping path: a camera driving forward
// sees the points ahead with little parallax (measured in the office: 1-2 m of depth
// error at 10-30 m with a 1 deg parallax gate alone). A third view exposes mismatches.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/orb_features.hpp"

namespace vireloc::internal {

struct TriangulationOptions {
  int max_hamming_distance = 50;      // bits, of 256 (the relocalizer's matcher too)
  double ratio = 0.8;                 // best < ratio x second best among epipolar candidates
  int max_octave_difference = 2;      // partners stand < 4 m apart: scale changes little
  double epipolar_band_px = 2.0;      // x the octave's scale
  double max_reprojection_px = 2.45;  // x the octave's scale (chi-square 95 %, 2 dof, 1 px)
  double min_parallax_deg = 1.0;      // between the two most different rays
  double bearing_sigma_px = 1.0;      // a feature's position noise at octave 0, pixels
  // PnP weighs each point by its sigma as the query sees it (metric_point_pose.hpp), a
  // linear model of the depth error: past ~10 % of the depth the error is no longer
  // Gaussian in depth (it is in inverse depth) and the model misleads.
  double max_relative_sigma = 0.1;
  int min_views = 3;  // the new keyframe and at least two partners
  double min_depth_m = 0.1;
  double max_depth_m = 60.0;  // past any indoor wall; far points add no position
};

// One keyframe as triangulation sees it: its features, their rays as normalized image
// coordinates (undistorted), the camera's pose in W and its focal length (pixels per
// normalized unit, for the pixel thresholds) and the ORB pyramid's scale factor.
struct PosedFeatures {
  const OrbFeatures* features = nullptr;
  std::vector<Eigen::Vector2d> normalized;
  Pose X_WC = Pose::Identity();
  double focal_px = 1;
  double scale_factor = 1.2;
};

// Epipolar matches (feature of a, feature of b), one-to-one.
std::vector<std::pair<std::uint32_t, std::uint32_t>> MatchEpipolar(
    const PosedFeatures& a, const PosedFeatures& b, const TriangulationOptions& options);

struct TriangulatedTrack {
  std::uint32_t feature = 0;                                    // of the new keyframe
  std::vector<std::pair<int, std::uint32_t>> partner_features;  // (partner index, feature)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double parallax_deg = 0;
  double sigma_m = 0;  // standard deviation of p_W along its worst axis
};

// The map points the new keyframe `key` and its partners agree on.
std::vector<TriangulatedTrack> TriangulateTracks(const PosedFeatures& key,
                                                 const std::vector<PosedFeatures>& partners,
                                                 const TriangulationOptions& options);

}  // namespace vireloc::internal
