#include "sim/scenario/evaluation/scenario_metrics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace vireloc::sim {
namespace {

AttemptRecord Attempt(double guess_m, double final_m, bool success) {
  AttemptRecord attempt;
  attempt.top_guess = {guess_m, 1.0};
  attempt.best_of_top_k = {guess_m / 2, 1.0};
  attempt.top_point_guess = {guess_m, 1.0};
  attempt.top_object_guess = {guess_m * 0.1, 0.5};
  attempt.final_error = {final_m, 0.5};
  attempt.success = success;
  attempt.accepted_rank = success ? 1 : -1;
  return attempt;
}

TEST_CASE("nearest-rank percentiles", "[scenario][metrics]") {
  CHECK(Percentile({4, 1, 3, 2}, 0.5) == 2);
  CHECK(Percentile({4, 1, 3, 2}, 0.9) == 4);
  CHECK(Percentile({4, 1, 3, 2}, 1.0) == 4);
  CHECK(Percentile({4, 1, 3, 2}, 0.0) == 1);
  CHECK(Percentile({7}, 0.5) == 7);
  CHECK(std::isinf(Percentile({}, 0.5)));
  // Missing estimates sort last: half missing pushes the p90 to infinity, not the p50.
  CHECK(Percentile({1, 2, kMissing, kMissing}, 0.5) == 2);
  CHECK(std::isinf(Percentile({1, 2, kMissing, kMissing}, 0.9)));
  CHECK(std::isinf(Percentile({1, NAN}, 1.0)));
}

TEST_CASE("pose errors in metres and degrees", "[scenario][metrics]") {
  const PoseError error = ComparePoses(PlanarPose(1, 2, 0.0), PlanarPose(4, 6, M_PI / 18));
  CHECK(error.position_m == Approx(5.0));
  CHECK(error.angle_deg == Approx(10.0));
  CHECK(error.within(5.0, 10.0 + 1e-9));
  CHECK_FALSE(error.within(4.9, 11));
  CHECK_FALSE(PoseError{}.within(1e9, 1e9));
}

TEST_CASE("shares within the paper's bands", "[scenario][metrics]") {
  const Shares shares = ComputeShares({{0.1, 1}, {0.3, 1}, {0.4, 6}, {4, 9}, {6, 1}, {}});
  CHECK(shares.within_0_25m_2deg == Approx(1.0 / 6));
  CHECK(shares.within_0_5m_5deg == Approx(2.0 / 6));
  CHECK(shares.within_5m_10deg == Approx(4.0 / 6));
  CHECK(shares.within_5m == Approx(4.0 / 6));
  CHECK(shares.within_1m == Approx(3.0 / 6));
}

TEST_CASE("run metrics from attempts", "[scenario][metrics]") {
  std::vector<AttemptRecord> attempts = {Attempt(1, 0.05, true), Attempt(2, 0.08, true), Attempt(3, 3, false),
                                         Attempt(10, kMissing, false)};
  const RunMetrics m = ComputeMetrics(attempts, FeatureMode::kBoth);
  CHECK(m.attempts == 4);
  CHECK(m.success_rate == Approx(0.5));
  CHECK(m.guess_error_m.p50 == 2);
  CHECK(m.guess_error_m.max == 10);
  CHECK(m.best_of_top_k_error_m.p50 == 1);
  CHECK(std::isinf(m.final_error_m.max));
  REQUIRE(m.objects_guess_error_m);
  CHECK(m.objects_guess_error_m->p50 == Approx(0.2));
  CHECK(m.mean_accepted_rank == Approx(1.0));
  CHECK_FALSE(m.baseline_success_rate);
  const RunMetrics points_only = ComputeMetrics(attempts, FeatureMode::kPoints);
  CHECK_FALSE(points_only.objects_guess_error_m);
  CHECK(points_only.points_guess_error_m);
}

TEST_CASE("baseline metrics only with baseline attempts", "[scenario][metrics]") {
  std::vector<AttemptRecord> attempts = {Attempt(1, 0.05, true), Attempt(2, 0.08, true)};
  attempts[0].baseline_error = PoseError{8, 20};
  attempts[1].baseline_error = PoseError{0.05, 1};
  attempts[1].baseline_success = true;
  const RunMetrics m = ComputeMetrics(attempts, FeatureMode::kPoints);
  REQUIRE(m.baseline_success_rate);
  CHECK(*m.baseline_success_rate == Approx(0.5));
  CHECK(MetricValue(m, "success_gain_over_baseline") == Approx(0.5));
  // Its rates carry intervals too, over the attempts it ran.
  CHECK(MetricValue(m, "baseline.success_rate.lower95") == Approx(WilsonInterval(1, 2).low));
  CHECK(MetricValue(m, "baseline.wrong_accept_rate.upper95") == Approx(WilsonInterval(0, 2).high));
}

TEST_CASE("wrong accepts: accepted poses off by more than 0.5 m or 5 deg, add-on and baseline",
          "[scenario][metrics]") {
  CHECK_FALSE(IsWrongAccept(false, PoseError{20, 90}));  // not found is not a wrong accept
  CHECK_FALSE(IsWrongAccept(true, PoseError{0.4, 4}));
  CHECK(IsWrongAccept(true, PoseError{0.6, 1}));
  CHECK(IsWrongAccept(true, PoseError{0.1, 6}));
  std::vector<AttemptRecord> attempts = {Attempt(1, 0.05, true), Attempt(2, 13.0, false),
                                         Attempt(3, 3, false), Attempt(4, 0.3, false)};
  attempts[1].wrong_accept = true;
  attempts[2].wrong_accept = true;
  for (AttemptRecord& attempt : attempts) attempt.baseline_error = PoseError{};
  attempts[3].baseline_wrong_accept = true;
  const RunMetrics m = ComputeMetrics(attempts, FeatureMode::kPoints);
  CHECK(m.wrong_accept_rate == Approx(0.5));
  REQUIRE(m.baseline_wrong_accept_rate);
  CHECK(*m.baseline_wrong_accept_rate == Approx(0.25));
  CHECK(MetricValue(m, "wrong_accept_rate") == Approx(0.5));
  CHECK(MetricValue(m, "baseline.wrong_accept_rate") == Approx(0.25));
}

TEST_CASE("the visual check: the add-on without it, its refusals, the global search with it",
          "[scenario][metrics]") {
  // Attempt 1 ended right after a refused alias (without the check: a wrong accept);
  // attempt 2 was right all along; attempt 3 accepted an alias nothing could judge.
  std::vector<AttemptRecord> attempts = {Attempt(1, 0.05, true), Attempt(2, 0.05, true),
                                         Attempt(3, 7.2, false)};
  attempts[0].unchecked_error = PoseError{3.6, 0.2};
  attempts[0].unchecked_wrong_accept = true;
  attempts[0].refusals = 1;
  attempts[1].unchecked_success = true;
  attempts[1].refusals = 2;
  attempts[1].refusals_of_right_poses = 1;
  attempts[2].wrong_accept = attempts[2].unchecked_wrong_accept = true;
  attempts[2].check_verdict = "unknown";
  for (AttemptRecord& attempt : attempts) attempt.baseline_global_error = PoseError{7.2, 0};
  attempts[0].baseline_global_wrong_accept = attempts[1].baseline_global_wrong_accept = true;
  attempts[0].baseline_global_refused = true;  // refused: not found after the check
  attempts[1].baseline_global_refused = false;
  attempts[1].baseline_global_checked_wrong_accept = true;
  const RunMetrics m = ComputeMetrics(attempts, FeatureMode::kPoints);
  CHECK(m.visual_check.unchecked_wrong_accept_rate == Approx(2.0 / 3));
  CHECK(m.visual_check.unchecked_success_rate == Approx(1.0 / 3));
  CHECK(m.visual_check.refusals == 3);
  CHECK(m.visual_check.refusals_of_right_poses == 1);
  CHECK(m.visual_check.unverified_accepts == 1);
  CHECK(MetricValue(m, "unchecked.wrong_accept_rate") == Approx(2.0 / 3));
  CHECK(MetricValue(m, "unchecked.wrong_accept_rate.upper95") > 2.0 / 3);
  // Only attempts whose global answer was checked count: 1 wrong of 2.
  CHECK(MetricValue(m, "baseline_global_checked.wrong_accept_rate") == Approx(0.5));
  CHECK(MetricValue(m, "baseline_global.wrong_accept_rate") == Approx(2.0 / 3));
  // Without checked global answers the metric is absent, not 0.
  for (AttemptRecord& attempt : attempts) attempt.baseline_global_refused.reset();
  CHECK(std::isnan(MetricValue(ComputeMetrics(attempts, FeatureMode::kPoints),
                               "baseline_global_checked.wrong_accept_rate")));
}

TEST_CASE("multi-view runs report the last view alone beside", "[scenario][metrics]") {
  std::vector<AttemptRecord> attempts = {Attempt(1, 0.05, true), Attempt(2, 0.05, true)};
  CHECK_FALSE(ComputeMetrics(attempts, FeatureMode::kPoints).single_view);
  CHECK(std::isnan(
      MetricValue(ComputeMetrics(attempts, FeatureMode::kPoints), "single_view.success_rate")));
  attempts[0].single_view_success = true;
  attempts[1].single_view_success = false;
  attempts[1].single_view_wrong_accept = true;
  const RunMetrics m = ComputeMetrics(attempts, FeatureMode::kPoints);
  REQUIRE(m.single_view);
  CHECK(MetricValue(m, "single_view.success_rate") == Approx(0.5));
  CHECK(MetricValue(m, "single_view.wrong_accept_rate") == Approx(0.5));
  CHECK(MetricValue(m, "single_view.wrong_accept_rate.lower95") < 0.5);
}

TEST_CASE("rates carry 95 % Wilson intervals, and thresholds can name their bounds",
          "[scenario][metrics]") {
  // Reference values of the Wilson score interval (z = 1.96).
  const RateInterval four_of_twelve = WilsonInterval(4, 12);
  CHECK(four_of_twelve.low == Approx(0.1381).margin(1e-4));
  CHECK(four_of_twelve.high == Approx(0.6094).margin(1e-4));
  CHECK(WilsonInterval(0, 20).low == 0.0);
  CHECK(WilsonInterval(0, 20).high == Approx(0.1611).margin(1e-4));
  CHECK(WilsonInterval(20, 20).high == 1.0);
  CHECK(WilsonInterval(20, 20).low == Approx(0.8389).margin(1e-4));
  CHECK(WilsonInterval(0, 0).low == 0.0);  // nothing known
  CHECK(WilsonInterval(0, 0).high == 1.0);
  std::vector<AttemptRecord> attempts = {Attempt(1, 0.05, true), Attempt(2, 0.08, true),
                                         Attempt(3, 3, false)};
  const RunMetrics m = ComputeMetrics(attempts, FeatureMode::kPoints);
  REQUIRE(m.rate_intervals.count("success_rate"));
  CHECK(m.rate_intervals.at("success_rate").successes == 2);
  CHECK(m.rate_intervals.at("success_rate").trials == 3);
  CHECK(MetricValue(m, "success_rate.lower95") == Approx(WilsonInterval(2, 3).low));
  CHECK(MetricValue(m, "wrong_accept_rate.upper95") == Approx(WilsonInterval(0, 3).high));
  CHECK(
      std::isnan(MetricValue(m, "baseline_global.success_rate.lower95")));  // no global search here
  // Two of three is 0.67, but its lower bound is 0.21: a rate threshold on the bound fails.
  const auto results = EvaluateThresholds(
      m, {{"success_rate", ">=", 0.6, ""}, {"success_rate.lower95", ">=", 0.6, ""}});
  CHECK(results[0].pass);
  CHECK_FALSE(results[1].pass);
}

TEST_CASE("threshold evaluation", "[scenario][metrics]") {
  std::vector<AttemptRecord> attempts = {Attempt(1, 0.05, true), Attempt(2, 0.08, true), Attempt(3, 3, false)};
  const RunMetrics m = ComputeMetrics(attempts, FeatureMode::kPoints);
  const auto results = EvaluateThresholds(m, {{"success_rate", ">=", 0.6, ""},
                                              {"success_rate", ">=", 0.7, ""},
                                              {"guess_error_m.p50", "<=", 2, ""},
                                              {"guess_error_m.p50", "<", 2, ""},
                                              {"objects.guess_error_m.p50", "<=", 100, ""},
                                              {"baseline.success_rate", "<", 1, ""}});
  REQUIRE(results.size() == 6);
  CHECK(results[0].pass);
  CHECK(results[0].value == Approx(2.0 / 3));
  CHECK_FALSE(results[1].pass);
  CHECK(results[2].pass);
  CHECK_FALSE(results[3].pass);
  // Absent metrics (objects in a points run, baseline outside kidnap) never pass.
  CHECK(std::isnan(results[4].value));
  CHECK_FALSE(results[4].pass);
  CHECK_FALSE(results[5].pass);
  CHECK(Compare(kMissing, ">=", 1.5));
  CHECK_FALSE(Compare(kMissing, "<=", 1.5));
  CHECK(IsThresholdMetric("shares.within_5m_10deg"));
  CHECK_FALSE(IsThresholdMetric("shares.within_5m_11deg"));
}

}  // namespace
}  // namespace vireloc::sim
