#include "sim/scenario/evaluation/scenario_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace vireloc::sim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<double> Positions(const std::vector<PoseError>& errors) {
  std::vector<double> values;
  values.reserve(errors.size());
  for (const PoseError& error : errors) values.push_back(error.position_m);
  return values;
}

template <typename Get>
std::vector<PoseError> Collect(const std::vector<AttemptRecord>& attempts, Get get) {
  std::vector<PoseError> errors;
  errors.reserve(attempts.size());
  for (const AttemptRecord& attempt : attempts) errors.push_back(get(attempt));
  return errors;
}

using MetricGetter = std::function<double(const RunMetrics&)>;

void AddDistribution(std::map<std::string, MetricGetter>* table, const std::string& prefix,
                     std::function<std::optional<Distribution>(const RunMetrics&)> get) {
  (*table)[prefix + ".p50"] = [get](const RunMetrics& m) {
    auto d = get(m);
    return d ? d->p50 : NAN;
  };
  (*table)[prefix + ".p90"] = [get](const RunMetrics& m) {
    auto d = get(m);
    return d ? d->p90 : NAN;
  };
  (*table)[prefix + ".max"] = [get](const RunMetrics& m) {
    auto d = get(m);
    return d ? d->max : NAN;
  };
}

void AddShares(std::map<std::string, MetricGetter>* table, const std::string& prefix,
               std::function<std::optional<Shares>(const RunMetrics&)> get) {
  (*table)[prefix + ".within_0_25m_2deg"] = [get](const RunMetrics& m) {
    auto s = get(m);
    return s ? s->within_0_25m_2deg : NAN;
  };
  (*table)[prefix + ".within_0_5m_5deg"] = [get](const RunMetrics& m) {
    auto s = get(m);
    return s ? s->within_0_5m_5deg : NAN;
  };
  (*table)[prefix + ".within_5m_10deg"] = [get](const RunMetrics& m) {
    auto s = get(m);
    return s ? s->within_5m_10deg : NAN;
  };
  (*table)[prefix + ".within_5m"] = [get](const RunMetrics& m) {
    auto s = get(m);
    return s ? s->within_5m : NAN;
  };
  (*table)[prefix + ".within_1m"] = [get](const RunMetrics& m) {
    auto s = get(m);
    return s ? s->within_1m : NAN;
  };
}

// Built on each call (no mutable statics); small, and only used at load and evaluation.
std::map<std::string, MetricGetter> MetricTable() {
  std::map<std::string, MetricGetter> table;
  table["success_rate"] = [](const RunMetrics& m) { return m.success_rate; };
  table["baseline.success_rate"] = [](const RunMetrics& m) {
    return m.baseline_success_rate ? *m.baseline_success_rate : NAN;
  };
  table["wrong_accept_rate"] = [](const RunMetrics& m) { return m.wrong_accept_rate; };
  table["baseline.wrong_accept_rate"] = [](const RunMetrics& m) {
    return m.baseline_wrong_accept_rate ? *m.baseline_wrong_accept_rate : NAN;
  };
  table["baseline_global.success_rate"] = [](const RunMetrics& m) {
    return m.baseline_global ? m.baseline_global->success_rate : NAN;
  };
  table["baseline_global.wrong_accept_rate"] = [](const RunMetrics& m) {
    return m.baseline_global ? m.baseline_global->wrong_accept_rate : NAN;
  };
  table["success_gain_over_global_search"] = [](const RunMetrics& m) {
    return m.baseline_global ? m.success_rate - m.baseline_global->success_rate : NAN;
  };
  table["success_gain_over_baseline"] = [](const RunMetrics& m) {
    return m.baseline_success_rate ? m.success_rate - *m.baseline_success_rate : NAN;
  };
  table["unchecked.success_rate"] = [](const RunMetrics& m) {
    return m.visual_check.unchecked_success_rate;
  };
  table["unchecked.wrong_accept_rate"] = [](const RunMetrics& m) {
    return m.visual_check.unchecked_wrong_accept_rate;
  };
  table["single_view.success_rate"] = [](const RunMetrics& m) {
    return m.single_view ? m.single_view->success_rate : NAN;
  };
  table["single_view.wrong_accept_rate"] = [](const RunMetrics& m) {
    return m.single_view ? m.single_view->wrong_accept_rate : NAN;
  };
  table["baseline_global_checked.success_rate"] = [](const RunMetrics& m) {
    return m.visual_check.global_checked_success_rate.value_or(NAN);
  };
  table["baseline_global_checked.wrong_accept_rate"] = [](const RunMetrics& m) {
    return m.visual_check.global_checked_wrong_accept_rate.value_or(NAN);
  };
  for (const char* rate :
       {"success_rate", "wrong_accept_rate", "baseline.success_rate", "baseline.wrong_accept_rate",
        "baseline_global.success_rate", "baseline_global.wrong_accept_rate",
        "unchecked.success_rate", "unchecked.wrong_accept_rate",
        "baseline_global_checked.success_rate", "baseline_global_checked.wrong_accept_rate",
        "single_view.success_rate", "single_view.wrong_accept_rate"}) {
    const std::string name = rate;
    table[name + ".lower95"] = [name](const RunMetrics& m) {
      const auto found = m.rate_intervals.find(name);
      return found == m.rate_intervals.end() ? NAN : found->second.low;
    };
    table[name + ".upper95"] = [name](const RunMetrics& m) {
      const auto found = m.rate_intervals.find(name);
      return found == m.rate_intervals.end() ? NAN : found->second.high;
    };
  }
  AddDistribution(&table, "guess_error_m",
                  [](const RunMetrics& m) { return std::optional(m.guess_error_m); });
  AddDistribution(&table, "guess_error_deg",
                  [](const RunMetrics& m) { return std::optional(m.guess_error_deg); });
  AddDistribution(&table, "best_of_top_k_error_m",
                  [](const RunMetrics& m) { return std::optional(m.best_of_top_k_error_m); });
  AddDistribution(&table, "final_error_m",
                  [](const RunMetrics& m) { return std::optional(m.final_error_m); });
  AddDistribution(&table, "points.guess_error_m",
                  [](const RunMetrics& m) { return m.points_guess_error_m; });
  AddDistribution(&table, "objects.guess_error_m",
                  [](const RunMetrics& m) { return m.objects_guess_error_m; });
  AddShares(&table, "shares", [](const RunMetrics& m) { return std::optional(m.guess_shares); });
  AddShares(&table, "points.shares", [](const RunMetrics& m) { return m.points_guess_shares; });
  AddShares(&table, "objects.shares", [](const RunMetrics& m) { return m.objects_guess_shares; });
  table["objects.reconstruction.within_share"] = [](const RunMetrics& m) {
    return m.object_reconstruction ? m.object_reconstruction->within_share : NAN;
  };
  table["objects.reconstruction.eligible"] = [](const RunMetrics& m) {
    return m.object_reconstruction ? m.object_reconstruction->eligible : NAN;
  };
  table["objects.reconstruction.ghosts"] = [](const RunMetrics& m) {
    return m.object_reconstruction ? m.object_reconstruction->ghosts : NAN;
  };
  return table;
}

}  // namespace

PoseError ComparePoses(const Pose& X_WB_true, const Pose& X_WB_estimate) {
  PoseError error;
  error.position_m = (X_WB_true.translation() - X_WB_estimate.translation()).norm();
  error.angle_deg = AngleBetween(X_WB_true, X_WB_estimate) * kRadToDeg;
  return error;
}

double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return kMissing;
  for (double& value : values) {
    if (std::isnan(value)) value = kMissing;
  }
  std::sort(values.begin(), values.end());
  const double clamped = std::clamp(p, 0.0, 1.0);
  // Nearest rank: the smallest value with at least p of the values at or below it.
  const std::size_t rank =
      static_cast<std::size_t>(std::ceil(clamped * static_cast<double>(values.size())));
  return values[rank == 0 ? 0 : rank - 1];
}

Distribution Summarize(const std::vector<double>& values) {
  Distribution distribution;
  distribution.p50 = Percentile(values, 0.5);
  distribution.p90 = Percentile(values, 0.9);
  distribution.max = Percentile(values, 1.0);
  return distribution;
}

Shares ComputeShares(const std::vector<PoseError>& errors) {
  Shares shares;
  if (errors.empty()) return shares;
  const double n = static_cast<double>(errors.size());
  for (const PoseError& error : errors) {
    shares.within_0_25m_2deg += error.within(0.25, 2.0) / n;
    shares.within_0_5m_5deg += error.within(0.5, 5.0) / n;
    shares.within_5m_10deg += error.within(5.0, 10.0) / n;
    shares.within_5m += (error.position_m <= 5.0) / n;
    shares.within_1m += (error.position_m <= 1.0) / n;
  }
  return shares;
}

RateInterval WilsonInterval(int successes, int trials, double z) {
  RateInterval interval;
  interval.successes = successes;
  interval.trials = trials;
  if (trials <= 0) return interval;  // nothing known: [0, 1]
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  interval.low = std::max(0.0, centre - half);
  interval.high = std::min(1.0, centre + half);
  return interval;
}

std::optional<RunMetrics::GlobalBaseline> GlobalBaselineOf(
    const std::vector<AttemptRecord>& attempts, RunMetrics* metrics) {
  RunMetrics::GlobalBaseline global;
  std::vector<double> final_m, time_ms;
  int successes = 0, wrong_accepts = 0;
  for (const AttemptRecord& attempt : attempts) {
    if (!attempt.baseline_global_error) continue;
    successes += attempt.baseline_global_success;
    wrong_accepts += attempt.baseline_global_wrong_accept;
    final_m.push_back(attempt.baseline_global_error->position_m);
    time_ms.push_back(attempt.baseline_global_ms);
  }
  if (final_m.empty()) return std::nullopt;
  const int trials = static_cast<int>(final_m.size());
  global.success_rate = static_cast<double>(successes) / trials;
  global.wrong_accept_rate = static_cast<double>(wrong_accepts) / trials;
  metrics->rate_intervals["baseline_global.success_rate"] = WilsonInterval(successes, trials);
  metrics->rate_intervals["baseline_global.wrong_accept_rate"] =
      WilsonInterval(wrong_accepts, trials);
  global.final_error_m = Summarize(final_m);
  global.time_ms_p50 = Percentile(time_ms, 0.5);
  return global;
}

RunMetrics::VisualCheck VisualCheckOf(const std::vector<AttemptRecord>& attempts,
                                      RunMetrics* metrics) {
  RunMetrics::VisualCheck check;
  int successes = 0, wrong_accepts = 0, global_trials = 0, global_successes = 0,
      global_wrong_accepts = 0;
  for (const AttemptRecord& a : attempts) {
    successes += a.unchecked_success;
    wrong_accepts += a.unchecked_wrong_accept;
    check.refusals += a.refusals;
    check.refusals_of_right_poses += a.refusals_of_right_poses;
    check.unverified_accepts += a.check_verdict == "unknown";
    if (a.baseline_global_refused) {
      ++global_trials;
      global_successes += a.baseline_global_checked_success;
      global_wrong_accepts += a.baseline_global_checked_wrong_accept;
    }
  }
  const int trials = static_cast<int>(attempts.size());
  check.unchecked_success_rate = static_cast<double>(successes) / trials;
  check.unchecked_wrong_accept_rate = static_cast<double>(wrong_accepts) / trials;
  metrics->rate_intervals["unchecked.success_rate"] = WilsonInterval(successes, trials);
  metrics->rate_intervals["unchecked.wrong_accept_rate"] = WilsonInterval(wrong_accepts, trials);
  if (global_trials > 0) {
    check.global_checked_success_rate = static_cast<double>(global_successes) / global_trials;
    check.global_checked_wrong_accept_rate =
        static_cast<double>(global_wrong_accepts) / global_trials;
    metrics->rate_intervals["baseline_global_checked.success_rate"] =
        WilsonInterval(global_successes, global_trials);
    metrics->rate_intervals["baseline_global_checked.wrong_accept_rate"] =
        WilsonInterval(global_wrong_accepts, global_trials);
  }
  return check;
}

std::optional<RunMetrics::SingleView> SingleViewOf(const std::vector<AttemptRecord>& attempts,
                                                   RunMetrics* metrics) {
  int trials = 0, successes = 0, wrong_accepts = 0;
  for (const AttemptRecord& a : attempts) {
    if (!a.single_view_success) continue;
    ++trials;
    successes += *a.single_view_success;
    wrong_accepts += a.single_view_wrong_accept;
  }
  if (trials == 0) return std::nullopt;
  metrics->rate_intervals["single_view.success_rate"] = WilsonInterval(successes, trials);
  metrics->rate_intervals["single_view.wrong_accept_rate"] = WilsonInterval(wrong_accepts, trials);
  return RunMetrics::SingleView{static_cast<double>(successes) / trials,
                                static_cast<double>(wrong_accepts) / trials};
}

namespace {

// The calibration of the ranked guesses' credibility, all and top only.
std::optional<RunMetrics::Credibility> CredibilityOf(const std::vector<AttemptRecord>& attempts) {
  std::vector<double> all_p, top_p;
  std::vector<bool> all_y, top_y;
  for (const AttemptRecord& attempt : attempts) {
    for (std::size_t r = 0; r < attempt.ranked.size(); ++r) {
      const GuessOutcome& outcome = attempt.ranked[r];
      all_p.push_back(outcome.guess.credibility);
      all_y.push_back(outcome.within_window);
      if (r == 0) {
        top_p.push_back(outcome.guess.credibility);
        top_y.push_back(outcome.within_window);
      }
    }
  }
  if (all_p.empty()) return std::nullopt;
  return RunMetrics::Credibility{Calibrate(all_p, all_y), Calibrate(top_p, top_y)};
}

}  // namespace

RunMetrics ComputeMetrics(const std::vector<AttemptRecord>& attempts, FeatureMode mode) {
  RunMetrics metrics;
  metrics.attempts = static_cast<int>(attempts.size());
  if (attempts.empty()) return metrics;
  const double n = static_cast<double>(attempts.size());
  int successes = 0, wrong_accepts = 0, baseline_runs = 0, baseline_successes = 0,
      baseline_wrong_accepts = 0, accepted = 0;
  double rank_sum = 0;
  std::vector<double> baseline_final_m;
  for (const AttemptRecord& attempt : attempts) {
    successes += attempt.success;
    wrong_accepts += attempt.wrong_accept;
    if (attempt.accepted_rank >= 0) {
      ++accepted;
      rank_sum += attempt.accepted_rank;
    }
    if (attempt.baseline_error) {
      ++baseline_runs;
      baseline_successes += attempt.baseline_success;
      baseline_wrong_accepts += attempt.baseline_wrong_accept;
      baseline_final_m.push_back(attempt.baseline_error->position_m);
    }
  }
  metrics.success_rate = successes / n;
  metrics.wrong_accept_rate = wrong_accepts / n;
  if (accepted > 0) metrics.mean_accepted_rank = rank_sum / accepted;
  const auto top = Collect(attempts, [](const AttemptRecord& a) { return a.top_guess; });
  metrics.guess_error_m = Summarize(Positions(top));
  std::vector<double> top_deg;
  for (const PoseError& error : top) top_deg.push_back(error.angle_deg);
  metrics.guess_error_deg = Summarize(top_deg);
  metrics.guess_shares = ComputeShares(top);
  metrics.best_of_top_k_error_m = Summarize(
      Positions(Collect(attempts, [](const AttemptRecord& a) { return a.best_of_top_k; })));
  metrics.final_error_m =
      Summarize(Positions(Collect(attempts, [](const AttemptRecord& a) { return a.final_error; })));
  if (mode != FeatureMode::kObjects) {
    const auto points = Collect(attempts, [](const AttemptRecord& a) { return a.top_point_guess; });
    metrics.points_guess_error_m = Summarize(Positions(points));
    metrics.points_guess_shares = ComputeShares(points);
  }
  if (mode != FeatureMode::kPoints) {
    const auto objects =
        Collect(attempts, [](const AttemptRecord& a) { return a.top_object_guess; });
    metrics.objects_guess_error_m = Summarize(Positions(objects));
    metrics.objects_guess_shares = ComputeShares(objects);
  }
  std::vector<double> attempt_ms;
  for (const AttemptRecord& a : attempts)
    attempt_ms.push_back(a.timing.points_ms + a.timing.objects_ms + a.timing.localizer_ms);
  metrics.attempt_time_ms_p50 = Percentile(attempt_ms, 0.5);
  metrics.baseline_global = GlobalBaselineOf(attempts, &metrics);
  metrics.visual_check = VisualCheckOf(attempts, &metrics);
  metrics.single_view = SingleViewOf(attempts, &metrics);
  metrics.credibility = CredibilityOf(attempts);
  const int trials = static_cast<int>(attempts.size());
  metrics.rate_intervals["success_rate"] = WilsonInterval(successes, trials);
  metrics.rate_intervals["wrong_accept_rate"] = WilsonInterval(wrong_accepts, trials);
  if (baseline_runs > 0) {
    metrics.baseline_success_rate = static_cast<double>(baseline_successes) / baseline_runs;
    metrics.baseline_wrong_accept_rate =
        static_cast<double>(baseline_wrong_accepts) / baseline_runs;
    metrics.rate_intervals["baseline.success_rate"] = WilsonInterval(baseline_successes, baseline_runs);
    metrics.rate_intervals["baseline.wrong_accept_rate"] =
        WilsonInterval(baseline_wrong_accepts, baseline_runs);
    metrics.baseline_final_error_m = Summarize(baseline_final_m);
  }
  return metrics;
}

const std::vector<std::string>& ThresholdMetricNames() {
  // A constant table (never mutated after its first construction).
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    for (const auto& entry : MetricTable()) result.push_back(entry.first);
    return result;
  }();
  return names;
}

bool IsThresholdMetric(const std::string& name) {
  const auto& names = ThresholdMetricNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool IsComparator(const std::string& comparator) {
  return comparator == "<" || comparator == "<=" || comparator == ">" || comparator == ">=";
}

double MetricValue(const RunMetrics& metrics, const std::string& name) {
  const auto table = MetricTable();
  const auto found = table.find(name);
  return found == table.end() ? NAN : found->second(metrics);
}

bool Compare(double value, const std::string& comparator, double limit) {
  // NaN (a metric this run does not have) never passes; infinity compares as a number
  // (an error distribution dominated by attempts without an estimate is "large").
  if (std::isnan(value)) return false;
  if (comparator == "<") return value < limit;
  if (comparator == "<=") return value <= limit;
  if (comparator == ">") return value > limit;
  if (comparator == ">=") return value >= limit;
  return false;
}

std::vector<ThresholdResult> EvaluateThresholds(const RunMetrics& metrics,
                                                const std::vector<ThresholdSpec>& thresholds) {
  std::vector<ThresholdResult> results;
  for (const ThresholdSpec& spec : thresholds) {
    ThresholdResult result;
    result.spec = spec;
    result.value = MetricValue(metrics, spec.metric);
    result.pass = Compare(result.value, spec.comparator, spec.limit);
    results.push_back(result);
  }
  return results;
}

}  // namespace vireloc::sim
