/// @file
/// vireloc::PoseGuess: one initial pose for the robot's LiDAR localizer, as the
/// Relocalizer ranks them, with the evidence behind it.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "vireloc/frames.hpp"

namespace vireloc {

/// How a guess stands among the other guesses of the same query: the context its own
/// scores do not carry. Filled by the Relocalizer.
struct GuessAgreement {
  /// A guess of the other pipeline (points for an object guess, objects for a point
  /// guess) lies within the localizer's window of this one: two independent kinds of
  /// evidence point at one place.
  bool corroborated = false;
  /// The strongest rival: the best guess of the same pipeline outside the window of this
  /// one, as its support over both (rival / (rival + this)), in [0, 1): 0 when there is
  /// none, 0.5 when another place matches as well. Support is matched features for
  /// points, detections explained for objects: a look-alike rarely matches as much as the
  /// right place, and the right place has no rival as strong as itself.
  double rival_share = 0;
  /// The share of the map's keyframes whose position lies within the window's distance
  /// of this guess: the chance a guess anywhere near here lands in the window anyway (in
  /// a small room nearly 1, along a long corridor small).
  double map_share = 0;
  /// Multi-view: (views - 1) / (views taken - 1), the share of the other views that
  /// agree; 0 for a single view.
  double view_agreement = 0;
};

/// Which pipeline a guess came from.
enum class GuessSource { kPoints, kObjects };
/// "points" or "objects".
const char* ToString(GuessSource source);

/// One initial pose guess for the robot's LiDAR localizer.
struct PoseGuess {
  Pose X_WB = Pose::Identity();  ///< the robot base in the map frame W
  GuessSource source = GuessSource::kPoints;
  int camera_id = 0;  ///< the CameraInfo::camera_id of the query image it came from
  /// Points: PnP inliers of a metric guess, else matched ORB features (higher is
  /// better). Objects: mean over detections of 1 - IoU of the projected map objects
  /// (lower is better, 0 perfect).
  double score = 0;
  /// Points: matched ORB features. Objects: detections explained (inliers).
  int matches = 0;
  /// X_WB was solved from the image: PnP against the map points for points
  /// (MetricPointOptions), always for objects; false for a keyframe's recorded pose.
  bool metric = false;
  int inliers = 0;  ///< points: PnP inliers of a metric guess, else 0
  /// Multi-view relocalization: the views with a guess within the localizer's window of
  /// this one (itself included); 1 for a single view.
  int views = 1;
  /// How the guess stands among the query's other guesses (what the credibility model
  /// reads beside the fields above).
  GuessAgreement agreement;
  /// The probability that this guess lies within the LiDAR localizer's window of the true
  /// pose (position only when !heading_known), by the Relocalizer's CredibilityModel
  /// (credibility.hpp); guesses are ordered by it unless CredibilityOptions says not.
  double credibility = 0;
  std::uint32_t keyframe_id = 0;  ///< points: the keyframe whose recorded pose this is
  /// False for an upward camera's keyframe-pose guess: the ceiling looks alike at every
  /// heading, so only the position is known; TryGuesses tries it at headings around the
  /// circle. A metric guess knows its heading from any camera.
  bool heading_known = true;
  /// Covariance of X_WB in (x, y, z, roll, pitch, yaw), metres and radians, the layout of
  /// geometry_msgs/PoseWithCovariance; yaw's variance is pi^2 when !heading_known.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

}  // namespace vireloc
