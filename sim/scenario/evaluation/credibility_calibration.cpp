#include "sim/scenario/evaluation/credibility_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::sim {
namespace {

// Mann-Whitney: the share of (within, outside) pairs ordered right, ties half.
double RocAuc(const std::vector<double>& predicted, const std::vector<bool>& within,
              std::size_t n) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return predicted[a] < predicted[b]; });
  double positive_rank_sum = 0;
  double positives = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && predicted[order[j]] == predicted[order[i]]) ++j;
    const double mid_rank = (i + j + 1) / 2.0;  // ranks i+1 .. j, averaged over the tie
    for (std::size_t k = i; k < j; ++k) {
      if (within[order[k]]) {
        positive_rank_sum += mid_rank;
        ++positives;
      }
    }
    i = j;
  }
  const double negatives = static_cast<double>(n) - positives;
  if (positives == 0 || negatives == 0) return 0.5;
  return (positive_rank_sum - positives * (positives + 1) / 2) / (positives * negatives);
}

}  // namespace

CredibilityCalibration Calibrate(const std::vector<double>& predicted,
                                 const std::vector<bool>& within, int bin_count) {
  bin_count = std::max(1, bin_count);
  CredibilityCalibration out;
  for (int b = 0; b < bin_count; ++b)
    out.bins.push_back(
        {static_cast<double>(b) / bin_count, static_cast<double>(b + 1) / bin_count});
  std::vector<double> predicted_sum(bin_count, 0.0);
  const std::size_t n = std::min(predicted.size(), within.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double p = std::clamp(predicted[i], 0.0, 1.0);
    const double y = within[i] ? 1.0 : 0.0;
    const double clamped = std::clamp(p, 1e-6, 1.0 - 1e-6);
    out.brier += (p - y) * (p - y);
    out.log_loss -= within[i] ? std::log(clamped) : std::log(1.0 - clamped);
    const int b = std::min(bin_count - 1, static_cast<int>(p * bin_count));
    ++out.bins[b].guesses;
    out.bins[b].within += within[i];
    predicted_sum[b] += p;
    out.within += within[i];
  }
  out.guesses = static_cast<int>(n);
  if (n == 0) return out;
  out.brier /= n;
  out.auc = RocAuc(predicted, within, n);
  out.log_loss /= n;
  for (int b = 0; b < bin_count; ++b) {
    ReliabilityBin& bin = out.bins[b];
    if (bin.guesses == 0) continue;
    bin.mean_predicted = predicted_sum[b] / bin.guesses;
    const double observed = static_cast<double>(bin.within) / bin.guesses;
    out.ece += std::abs(bin.mean_predicted - observed) * bin.guesses / n;
  }
  return out;
}

}  // namespace vireloc::sim
