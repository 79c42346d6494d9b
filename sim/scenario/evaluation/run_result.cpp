#include "sim/scenario/evaluation/run_result.hpp"

#include <cmath>
#include <cstdio>

namespace vireloc::sim {
namespace {

// JSON has no infinity: a value missing for too many attempts is written as null.
nlohmann::json Number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

// A vector with a missing (non-finite) component is missing as a whole.
nlohmann::json VectorJson(const Eigen::Vector3d& v) {
  if (!v.allFinite()) return nullptr;
  return {v.x(), v.y(), v.z()};
}

nlohmann::json DistributionJson(const Distribution& distribution) {
  return {{"p50", Number(distribution.p50)},
          {"p90", Number(distribution.p90)},
          {"max", Number(distribution.max)}};
}

nlohmann::json SharesJson(const Shares& shares) {
  return {{"within_0_25m_2deg", shares.within_0_25m_2deg},
          {"within_0_5m_5deg", shares.within_0_5m_5deg},
          {"within_5m_10deg", shares.within_5m_10deg},
          {"within_5m", shares.within_5m},
          {"within_1m", shares.within_1m}};
}

nlohmann::json CalibrationJson(const CredibilityCalibration& c) {
  nlohmann::json bins = nlohmann::json::array();
  for (const ReliabilityBin& bin : c.bins) {
    bins.push_back({{"low", bin.low},
                    {"high", bin.high},
                    {"guesses", bin.guesses},
                    {"within", bin.within},
                    {"mean_predicted", bin.mean_predicted}});
  }
  return {
      {"guesses", c.guesses}, {"within", c.within}, {"brier", c.brier}, {"log_loss", c.log_loss},
      {"ece", c.ece},         {"auc", c.auc},       {"bins", bins}};
}

}  // namespace

std::string CsvCell(double value) {
  if (!std::isfinite(value)) return "";
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", value);
  return text;
}

bool RunResult::AllThresholdsPass() const {
  for (const ThresholdResult& threshold : thresholds) {
    if (!threshold.pass && threshold.spec.expected_failure.empty()) return false;
  }
  return true;
}

namespace {

nlohmann::json SessionsJson(const RunResult& result) {
  nlohmann::json sessions = nlohmann::json::array();
  for (const LaterSessionStats& s : result.sessions) {
    sessions.push_back({{"name", s.name},
                        {"frames", s.frames},
                        {"keyframes", s.keyframes},
                        {"keyframes_added", s.keyframes_added},
                        {"skipped_known_view", s.skipped_known_view},
                        {"objects", s.objects},
                        {"objects_reestimated", s.objects_reestimated},
                        {"objects_retired", s.objects_retired},
                        {"objects_added", s.objects_added},
                        {"moved_objects", s.moved_objects},
                        {"moved_at_new_place", s.moved_at_new_place},
                        {"moved_left_at_old_place", s.moved_left_at_old_place},
                        {"moved_new_place_error_m_p50", Number(s.moved_new_place_error_m_p50)},
                        {"removed_objects", s.removed_objects},
                        {"removed_left_in_map", s.removed_left_in_map},
                        {"object_radius_m", kSessionObjectRadiusM}});
  }
  return sessions;
}

}  // namespace

nlohmann::json SummaryJson(const RunResult& result) {
  const RunMetrics& m = result.metrics;
  nlohmann::json summary;
  summary["scenario"] = result.scenario;
  summary["seed"] = result.seed;
  summary["features"] = ToString(result.features);
  summary["relocalization"] = result.kidnap ? "kidnap" : "offset_path";
  summary["views"] = {{"count", result.view_count}, {"turn_deg", result.view_turn_deg}};
  if (m.single_view) {
    summary["single_view"] = {{"success_rate", m.single_view->success_rate},
                              {"wrong_accept_rate", m.single_view->wrong_accept_rate}};
  }
  summary["attempts"] = m.attempts;
  summary["success_rate"] = m.success_rate;
  summary["wrong_accept_rate"] = m.wrong_accept_rate;
  summary["time_ms_p50"] = Number(m.attempt_time_ms_p50);
  nlohmann::json intervals = nlohmann::json::object();
  for (const auto& [rate, interval] : m.rate_intervals) {
    intervals[rate] = {{"low", interval.low},
                       {"high", interval.high},
                       {"successes", interval.successes},
                       {"trials", interval.trials}};
  }
  summary["intervals_95"] = intervals;
  summary["guess_error_m"] = DistributionJson(m.guess_error_m);
  summary["guess_error_deg"] = DistributionJson(m.guess_error_deg);
  summary["best_of_top_k_error_m"] = DistributionJson(m.best_of_top_k_error_m);
  summary["final_error_m"] = DistributionJson(m.final_error_m);
  summary["shares"] = SharesJson(m.guess_shares);
  summary["mean_accepted_rank"] = Number(m.mean_accepted_rank);
  if (m.points_guess_error_m) {
    summary["points"] = {{"guess_error_m", DistributionJson(*m.points_guess_error_m)},
                         {"shares", SharesJson(*m.points_guess_shares)}};
  }
  if (m.objects_guess_error_m) {
    summary["objects"] = {{"guess_error_m", DistributionJson(*m.objects_guess_error_m)},
                          {"shares", SharesJson(*m.objects_guess_shares)}};
  }
  if (m.object_reconstruction) {
    const ReconstructionMetrics& r = *m.object_reconstruction;
    summary["objects"]["reconstruction"] = {{"eligible", r.eligible},
                                            {"within", r.within},
                                            {"within_share", r.within_share},
                                            {"map_objects", r.map_objects},
                                            {"ghosts", r.ghosts},
                                            {"center_error_m_p50", Number(r.center_error_m_p50)}};
    nlohmann::json entries = nlohmann::json::array();
    for (const ReconstructionMetrics::Entry& e : r.entries) {
      entries.push_back({{"name", e.name},
                         {"label", e.label},
                         {"detected_frames", e.detected_frames},
                         {"view_span_deg", e.view_span_deg},
                         {"map_object", e.map_object_id},
                         {"center_error_m", Number(e.center_error_m)},
                         {"center_error_W_m", VectorJson(e.center_error_W_m)},
                         {"true_size_W_m", VectorJson(e.true_size_W_m)}});
    }
    summary["objects"]["reconstruction"]["objects"] = std::move(entries);
  }
  if (m.baseline_success_rate) {
    summary["baseline"] = {{"seeded_from", result.baseline_seeding},
                           {"success_rate", *m.baseline_success_rate},
                           {"wrong_accept_rate", *m.baseline_wrong_accept_rate},
                           {"final_error_m", DistributionJson(*m.baseline_final_error_m)}};
  }
  if (m.baseline_global) {
    summary["baseline_global"] = {
        {"searched", result.baseline_global_search},
        {"success_rate", m.baseline_global->success_rate},
        {"wrong_accept_rate", m.baseline_global->wrong_accept_rate},
        {"final_error_m", DistributionJson(m.baseline_global->final_error_m)},
        {"time_ms_p50", Number(m.baseline_global->time_ms_p50)}};
  }
  if (m.credibility) {
    summary["credibility"] = {{"all", CalibrationJson(m.credibility->all)},
                              {"top", CalibrationJson(m.credibility->top)}};
  }
  {
    const RunMetrics::VisualCheck& c = m.visual_check;
    summary["visual_check"] = {{"unchecked_success_rate", c.unchecked_success_rate},
                               {"unchecked_wrong_accept_rate", c.unchecked_wrong_accept_rate},
                               {"refusals", c.refusals},
                               {"refusals_of_right_poses", c.refusals_of_right_poses},
                               {"unverified_accepts", c.unverified_accepts}};
    if (c.global_checked_success_rate) {
      summary["baseline_global_checked"] = {
          {"success_rate", *c.global_checked_success_rate},
          {"wrong_accept_rate", *c.global_checked_wrong_accept_rate}};
    }
  }
  summary["mapping"] = {{"frames", result.mapping.frames},
                        {"keyframes", result.mapping.keyframes},
                        {"map_points", result.mapping.map_points},
                        {"objects", result.mapping.objects},
                        {"path_length_m", result.mapping.path_length_m},
                        {"spins", result.mapping.spins},
                        {"slam_error_m_p50", result.mapping.slam_error_m_p50},
                        {"slam_error_m_max", result.mapping.slam_error_m_max},
                        {"slam_error_deg_max", result.mapping.slam_error_deg_max},
                        {"slam_loop_closures", result.mapping.slam_loop_closures},
                        {"visual_map", result.mapping.visual_map_file},
                        {"grid_map", result.mapping.grid_map_file}};
  if (!result.sessions.empty()) summary["sessions"] = SessionsJson(result);
  if (result.first_session_map) {
    const FirstSessionMapMetrics& f = *result.first_session_map;
    summary["first_session_map"] = {{"success_rate", f.success_rate},
                                    {"wrong_accept_rate", f.wrong_accept_rate},
                                    {"shares", SharesJson(f.shares)}};
    if (f.points_shares)
      summary["first_session_map"]["points"] = {{"shares", SharesJson(*f.points_shares)}};
    if (f.objects_shares)
      summary["first_session_map"]["objects"] = {{"shares", SharesJson(*f.objects_shares)}};
  }
  nlohmann::json thresholds = nlohmann::json::array();
  for (const ThresholdResult& threshold : result.thresholds) {
    thresholds.push_back({{"metric", threshold.spec.metric},
                          {"comparator", threshold.spec.comparator},
                          {"limit", threshold.spec.limit},
                          {"value", Number(threshold.value)},
                          {"pass", threshold.pass}});
    if (!threshold.spec.expected_failure.empty())
      thresholds.back()["expected_failure"] = threshold.spec.expected_failure;
  }
  summary["thresholds"] = thresholds;
  summary["all_thresholds_pass"] = result.AllThresholdsPass();
  summary["notes"] = result.notes;
  nlohmann::json timing = nlohmann::json::object();
  for (const auto& [stage, ms] : result.timing_ms) timing[stage + "_ms"] = ms;
  summary[kTimingKey] = timing;
  return summary;
}

// The global search's columns of attempts.csv (empty where it did not run).
std::string GlobalSearchCells(const AttemptRecord& a) {
  if (!a.baseline_global_error) return ",,,";
  return CsvCell(a.baseline_global_error->position_m) + "," +
         (a.baseline_global_success ? "1" : "0") + "," +
         (a.baseline_global_wrong_accept ? "1" : "0") + "," + CsvCell(a.baseline_global_ms);
}

// What the guesses rest on; a count of -1 (no such guess, not evaluated) is empty.
std::string EvidenceCells(const AttemptRecord& a) {
  const auto count = [](int n) { return n < 0 ? std::string() : std::to_string(n); };
  return count(a.top_point_guess_matches) + "," + CsvCell(a.top_object_guess_mean_iou) + "," +
         count(a.top_object_guess_inliers) + "," + std::to_string(a.usable_detections) + "," +
         count(a.map_objects_in_view) + "," + count(a.top_point_guess_inliers);
}

// What the visual check did: the pose without it, refusals, the final pose's evidence,
// and the global search's answer after it (empty where it did not run).
std::string VisualCheckCells(const AttemptRecord& a) {
  std::string global = ",";
  if (a.baseline_global_refused) {
    global = std::string(*a.baseline_global_refused ? "1" : "0") + "," +
             (a.baseline_global_checked_wrong_accept ? "1" : "0");
  }
  return CsvCell(a.unchecked_error.position_m) + "," + (a.unchecked_wrong_accept ? "1" : "0") +
         "," + std::to_string(a.refusals) + "," + std::to_string(a.refusals_of_right_poses) + "," +
         a.check_verdict + "," + a.check_cameras + "," + global;
}

std::string AttemptsCsv(const std::vector<AttemptRecord>& attempts) {
  std::string csv =
      "attempt,t_s,true_x_m,true_y_m,true_yaw_deg,guesses,top_guess_error_m,top_guess_error_deg,"
      "best_of_top_k_error_m,best_of_top_k_error_deg,top_point_guess_error_m,top_object_guess_"
      "error_m,"
      "accepted_rank,final_error_m,final_error_deg,success,baseline_final_error_m,baseline_success,"
      "capture_ms,points_ms,objects_ms,localizer_ms,wrong_accept,baseline_wrong_accept,"
      "global_search_final_error_m,global_search_success,global_search_wrong_accept,global_search_"
      "ms,top_point_guess_matches,top_object_guess_mean_iou,top_object_guess_inliers,usable_"
      "detections,map_objects_in_view,top_point_guess_inliers,unchecked_final_error_m,unchecked_"
      "wrong_"
      "accept,refusals,refusals_of_right_poses,check_verdict,check_matched_of_predicted,global_"
      "search_refused,global_search_checked_wrong_accept\n";
  for (const AttemptRecord& a : attempts) {
    const Eigen::Vector3d t = a.X_MB_true.translation();
    const double yaw_deg = YawOf(a.X_MB_true) * 180.0 / M_PI;
    csv += std::to_string(a.index) + "," + CsvCell(a.time_s) + "," + CsvCell(t.x()) + "," +
           CsvCell(t.y()) + "," + CsvCell(yaw_deg) + "," + std::to_string(a.guesses) + "," +
           CsvCell(a.top_guess.position_m) + "," + CsvCell(a.top_guess.angle_deg) + "," +
           CsvCell(a.best_of_top_k.position_m) + "," + CsvCell(a.best_of_top_k.angle_deg) + "," +
           CsvCell(a.top_point_guess.position_m) + "," + CsvCell(a.top_object_guess.position_m) +
           "," + std::to_string(a.accepted_rank) + "," + CsvCell(a.final_error.position_m) + "," +
           CsvCell(a.final_error.angle_deg) + "," + (a.success ? "1" : "0") + "," +
           (a.baseline_error ? CsvCell(a.baseline_error->position_m) : "") + "," +
           (a.baseline_error ? (a.baseline_success ? "1" : "0") : "") + "," +
           CsvCell(a.timing.capture_ms) + "," + CsvCell(a.timing.points_ms) + "," +
           CsvCell(a.timing.objects_ms) + "," + CsvCell(a.timing.localizer_ms) + "," +
           (a.wrong_accept ? "1" : "0") + "," +
           (a.baseline_error ? (a.baseline_wrong_accept ? "1" : "0") : "") + "," +
           GlobalSearchCells(a) + "," + EvidenceCells(a) + "," + VisualCheckCells(a) + "\n";
  }
  return csv;
}

}  // namespace vireloc::sim
