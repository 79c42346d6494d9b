// How well the guesses' credibility (the SDK's probability that a guess lies within the
// localizer's window) matches what happened: the reliability diagram's bins, the Brier
// score, the log-loss, the expected calibration error and the ROC AUC. Pure functions on plain
// data.
#pragma once

#include <vector>

namespace vireloc::sim {

struct ReliabilityBin {
  double low = 0, high = 0;  // predicted probability in [low, high) ([low, 1] for the last)
  int guesses = 0, within = 0;
  double mean_predicted = 0;  // 0 when empty
};

struct CredibilityCalibration {
  int guesses = 0, within = 0;
  double brier = 0;     // mean (p - y)^2: 0 perfect, 0.25 a coin
  double log_loss = 0;  // mean -ln p(y), p clamped to [1e-6, 1 - 1e-6]
  // Expected calibration error: sum over bins of |mean predicted - observed| weighted by
  // the bin's share of guesses.
  double ece = 0;
  // Discrimination, which calibration alone does not show (a constant at the base rate is
  // calibrated): the probability that a guess within the window has the higher credibility
  // than one outside (ROC AUC; ties count half). 0.5 when one class is absent.
  double auc = 0.5;
  std::vector<ReliabilityBin> bins;
};

// `predicted[i]` in [0, 1] (clamped), `within[i]` its outcome; the sizes must match
// (the shorter decides otherwise). `bin_count` equal-width bins, >= 1.
CredibilityCalibration Calibrate(const std::vector<double>& predicted,
                                 const std::vector<bool>& within, int bin_count = 10);

}  // namespace vireloc::sim
