#include "vireloc/credibility.hpp"

#include <algorithm>
#include <cmath>

#include "relocalization/logistic.hpp"

namespace vireloc {

const std::array<const char*, kCredibilityFeatureCount>& CredibilityFeatureNames() {
  static const std::array<const char*, kCredibilityFeatureCount> names = {
      "bias",        "objects",   "metric_points",   "log_matches",
      "log_inliers", "mean_iou",  "log_explained",   "corroborated",
      "rival_share", "map_share", "heading_unknown", "view_agreement"};
  return names;
}

CredibilityFeatureVector CredibilityFeatures(const PoseGuess& guess) {
  const bool objects = guess.source == GuessSource::kObjects;
  const bool metric_points = !objects && guess.metric;
  CredibilityFeatureVector x{};
  x[0] = 1.0;
  x[1] = objects ? 1.0 : 0.0;
  x[2] = metric_points ? 1.0 : 0.0;
  x[3] = objects ? 0.0 : std::log1p(std::max(0, guess.matches));
  x[4] = metric_points ? std::log1p(std::max(0, guess.inliers)) : 0.0;
  x[5] = objects ? std::clamp(1.0 - guess.score, 0.0, 1.0) : 0.0;
  x[6] = objects ? std::log1p(std::max(0, guess.matches)) : 0.0;
  x[7] = guess.agreement.corroborated ? 1.0 : 0.0;
  x[8] = std::clamp(guess.agreement.rival_share, 0.0, 1.0);
  x[9] = std::clamp(guess.agreement.map_share, 0.0, 1.0);
  x[10] = guess.heading_known ? 0.0 : 1.0;
  x[11] = std::clamp(guess.agreement.view_agreement, 0.0, 1.0);
  return x;
}

// Fitted by ci/calibrate_credibility.sh (layout seeds 21 and 22 of the generated office,
// lab and warehouse; four views on seed 21) to 2,067 ranked guesses, 965 of them within
// the window: in-sample ROC AUC 0.81, ECE 0.02; leaving one kind out, AUC 0.70-0.83. Refit with
// that script when a feature changes; never on the shipped scenarios, which are what the model is
// judged on.
CredibilityModel DefaultCredibilityModel() {
  CredibilityModel model;
  model.weights = {
      +0.088715,  // bias
      -0.942555,  // objects
      -0.099420,  // metric_points
      +0.406955,  // log_matches
      +0.068443,  // log_inliers
      +0.345163,  // mean_iou
      -0.225261,  // log_explained
      +0.887132,  // corroborated
      -3.073917,  // rival_share
      +1.490667,  // map_share
      -0.856845,  // heading_unknown
      +0.864190,  // view_agreement
  };
  model.provenance =
      "DefaultCredibilityModel: ci/calibrate_credibility.sh, layout seeds 21 22; fitted to 2067 "
      "guesses (965 within the window)";
  return model;
}

double Credibility(const CredibilityModel& model, const PoseGuess& guess) {
  return internal::Sigmoid(internal::Logit(model.weights, CredibilityFeatures(guess)));
}

}  // namespace vireloc
