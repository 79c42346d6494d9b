/// @file
/// vireloc::CredibilityModel: one calibrated number per guess, the probability that it
/// lies within the LiDAR localizer's window of the true pose (the paper's future work:
/// one credibility score coupling point and object evidence). A logistic model over a
/// few features of a PoseGuess (CredibilityFeatures): its pipeline's own scores, whether
/// the other pipeline agrees, how it compares with the query's other guesses, and how
/// many of the views agree. Fitted by FitCredibility to guesses whose truth is known (the
/// simulator's trials on generated scenes, or a robot's own trials); the Relocalizer
/// orders its guesses by it. Being a probability, it is something a robot can act on:
/// hand the top guess over as /initialpose only above a level, or take another view
/// below it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vireloc/pose_guess.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

/// The features, in this order (CredibilityFeatureNames):
///  0 bias            1
///  1 objects         1 for an object guess, else 0
///  2 metric_points   1 for a point guess solved by PnP, else 0
///  3 log_matches     points: ln(1 + matched ORB features), else 0
///  4 log_inliers     metric points: ln(1 + PnP inliers), else 0
///  5 mean_iou        objects: mean IoU of the projected map objects (1 - score), else 0
///  6 log_explained   objects: ln(1 + detections explained), else 0
///  7 corroborated    1 when GuessAgreement::corroborated
///  8 rival_share     GuessAgreement::rival_share
///  9 map_share       GuessAgreement::map_share
/// 10 heading_unknown 1 when !heading_known (an upward camera's keyframe pose)
/// 11 view_agreement  GuessAgreement::view_agreement
inline constexpr int kCredibilityFeatureCount = 12;
using CredibilityFeatureVector = std::array<double, kCredibilityFeatureCount>;

/// The names above, as model files spell them.
const std::array<const char*, kCredibilityFeatureCount>& CredibilityFeatureNames();

/// The feature vector of one guess.
CredibilityFeatureVector CredibilityFeatures(const PoseGuess& guess);

/// logit P(within the window) = weights . CredibilityFeatures(guess).
struct CredibilityModel {
  CredibilityFeatureVector weights{};
  std::string provenance;  ///< what it was fitted on (free text, kept in the file)
};

/// The model the SDK ships: fitted by `ci/calibrate_credibility.sh` on generated scenes
/// (none of the shipped scenarios); docs/scenarios.md "Credibility of the guesses" gives
/// the fit and its calibration on the shipped scenarios.
CredibilityModel DefaultCredibilityModel();

/// The model's probability for a guess, in (0, 1).
double Credibility(const CredibilityModel& model, const PoseGuess& guess);

/// One guess whose truth is known.
struct CredibilitySample {
  PoseGuess guess;
  bool within_window = false;  ///< it lay within the localizer's window of the truth
};

/// Maximum likelihood (logistic regression) with an L2 penalty of `l2` x |w|^2 on every
/// weight but the bias, by Ceres' L-BFGS. The penalty keeps the weights finite where a
/// feature separates the samples perfectly. Errors on fewer than 10 samples, samples of
/// one class only, a negative or non-finite `l2`, or non-finite features.
Result<CredibilityModel> FitCredibility(const std::vector<CredibilitySample>& samples,
                                        double l2 = 1.0);

/// A model file: JSON {"format": "vireloc-credibility", "version": 1, "provenance": ...,
/// "weights": {name: weight, ...}}, written atomically. Load demands every feature name
/// exactly once, nothing else, and finite weights; errors name the file and the field.
Status SaveCredibilityModel(const std::string& path, const CredibilityModel& model);
Result<CredibilityModel> LoadCredibilityModel(const std::string& path);

}  // namespace vireloc
