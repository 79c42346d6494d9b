#include "sim/scenario/report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vireloc::sim {
namespace {

std::string Value(double value, const char* format = "%.3f") {
  if (std::isnan(value)) return "n/a";
  if (!std::isfinite(value)) return "none";
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

std::string Percent(double share) { return Value(100.0 * share, "%.1f %%"); }

std::string Row(const std::string& name, const std::string& value) {
  return "<tr><th>" + XmlEscape(name) + "</th><td>" + XmlEscape(value) + "</td></tr>\n";
}

std::string DistributionRow(const std::string& name, const Distribution& d) {
  return Row(name, "p50 " + Value(d.p50) + " / p90 " + Value(d.p90) + " / max " + Value(d.max));
}

std::vector<double> Column(const std::vector<AttemptRecord>& attempts,
                           double (*get)(const AttemptRecord&)) {
  std::vector<double> values;
  for (const AttemptRecord& attempt : attempts) values.push_back(get(attempt));
  return values;
}

// Large enough to show the interesting part of the curves: the p90 of the guesses,
// at least 1 m and at most 20 m.
double PlotRange(const RunMetrics& metrics) {
  double range = std::isfinite(metrics.guess_error_m.p90) ? metrics.guess_error_m.p90 * 1.2 : 10.0;
  return std::clamp(std::ceil(range), 1.0, 20.0);
}

std::string ThresholdTable(const RunResult& result) {
  if (result.thresholds.empty()) return "<p>No thresholds.</p>\n";
  std::string html = "<table><tr><th>metric</th><th>rule</th><th>value</th><th>result</th></tr>\n";
  for (const ThresholdResult& threshold : result.thresholds) {
    const bool expected = !threshold.spec.expected_failure.empty();
    const std::string verdict = threshold.pass ? (expected ? "pass (expected to fail)" : "pass")
                                : expected
                                    ? "FAIL (expected: " + threshold.spec.expected_failure + ")"
                                    : "FAIL";
    html += "<tr class=\"" +
            std::string(threshold.pass ? "pass"
                        : expected     ? "expected"
                                       : "fail") +
            "\"><td>" + XmlEscape(threshold.spec.metric) + "</td><td>" +
            XmlEscape(threshold.spec.comparator) + " " + Value(threshold.spec.limit, "%g") +
            "</td><td>" + Value(threshold.value, "%.4g") + "</td><td>" + XmlEscape(verdict) +
            "</td></tr>\n";
  }
  return html + "</table>\n";
}

std::string GuessPlot(const RunResult& result) {
  const auto& attempts = result.attempts;
  std::vector<CdfSeries> series;
  series.push_back({"top guess", "#1f77b4", Column(attempts, [](const AttemptRecord& a) {
                      return a.top_guess.position_m;
                    })});
  series.push_back(
      {"best of top-K", "#1f77b4",
       Column(attempts, [](const AttemptRecord& a) { return a.best_of_top_k.position_m; }), true});
  if (result.features == FeatureMode::kBoth) {
    series.push_back({"points only (top)", "#2ca02c", Column(attempts, [](const AttemptRecord& a) {
                        return a.top_point_guess.position_m;
                      })});
    series.push_back({"objects only (top)", "#9467bd", Column(attempts, [](const AttemptRecord& a) {
                        return a.top_object_guess.position_m;
                      })});
  }
  return CdfSvg("Visual guess error (add-on)", "distance to ground truth [m]", series,
                PlotRange(result.metrics));
}

ReliabilitySeries SeriesOf(const std::string& label, const std::string& color,
                           const CredibilityCalibration& calibration) {
  ReliabilitySeries series{label, color, {}};
  for (const ReliabilityBin& bin : calibration.bins) {
    if (bin.guesses == 0) continue;
    const RateInterval interval = WilsonInterval(bin.within, bin.guesses);
    series.points.push_back({bin.mean_predicted, static_cast<double>(bin.within) / bin.guesses,
                             interval.low, interval.high, bin.guesses});
  }
  return series;
}

// The reliability diagram of the guesses' credibility, or nothing without guesses.
std::string CredibilityPlot(const RunResult& result) {
  const auto& credibility = result.metrics.credibility;
  if (!credibility) return "";
  const auto label = [](const char* what, const CredibilityCalibration& c) {
    return std::string(what) + " (" + std::to_string(c.guesses) + ", ECE " + Value(c.ece, "%.3f") +
           ", Brier " + Value(c.brier, "%.3f") + ")";
  };
  return ReliabilitySvg(
      "Credibility: predicted vs observed (within the LiDAR window)",
      {SeriesOf(label("all ranked guesses", credibility->all), "#1f77b4", credibility->all),
       SeriesOf(label("top guesses", credibility->top), "#d62728", credibility->top)});
}

std::string FinalPlot(const RunResult& result) {
  std::vector<CdfSeries> series;
  series.push_back(
      {"after LiDAR, seeded by the add-on", "#d62728",
       Column(result.attempts, [](const AttemptRecord& a) { return a.final_error.position_m; })});
  if (result.metrics.baseline_success_rate) {
    series.push_back({"after LiDAR, without add-on (" + result.baseline_seeding + ")", "#7f7f7f",
                      Column(result.attempts,
                             [](const AttemptRecord& a) {
                               return a.baseline_error ? a.baseline_error->position_m : kMissing;
                             }),
                      true});
  }
  return CdfSvg("Final pose error (primary localizer)", "distance to ground truth [m]", series,
                1.0);
}

std::string Headline(const RunResult& result) {
  const RunMetrics& m = result.metrics;
  std::string html = "<table>\n";
  html += Row("scenario", result.scenario);
  html += Row("seed", std::to_string(result.seed));
  html += Row("features", ToString(result.features));
  html += Row("relocalization", result.kidnap ? "kidnap (random free spots)" : "offset path");
  html += Row("attempts", std::to_string(m.attempts));
  html += Row("success rate (final within 0.10 m, 2 deg)", Percent(m.success_rate));
  html += Row("wrong accepts (accepted, off by > 0.5 m or 5 deg)", Percent(m.wrong_accept_rate));
  if (m.baseline_success_rate) {
    html += Row("success rate without add-on (" + result.baseline_seeding + ")",
                Percent(*m.baseline_success_rate));
    html += Row("wrong accepts without add-on", Percent(*m.baseline_wrong_accept_rate));
  }
  if (const auto& global = m.baseline_global) {
    html += Row(
        "LiDAR-only global search (" + result.baseline_global_search + "): success / wrong accepts",
        Percent(global->success_rate) + " / " + Percent(global->wrong_accept_rate));
    html += Row("time per attempt, p50: add-on / global search [ms]",
                Value(m.attempt_time_ms_p50, "%.0f") + " / " + Value(global->time_ms_p50, "%.0f"));
  }
  html += DistributionRow("top guess error [m]", m.guess_error_m);
  html += DistributionRow("best of top-K error [m]", m.best_of_top_k_error_m);
  html += DistributionRow("final error [m]", m.final_error_m);
  if (m.points_guess_error_m)
    html += DistributionRow("points: top guess error [m]", *m.points_guess_error_m);
  if (m.objects_guess_error_m)
    html += DistributionRow("objects: top guess error [m]", *m.objects_guess_error_m);
  html += Row("top guess within 0.25 m, 2 deg", Percent(m.guess_shares.within_0_25m_2deg));
  html += Row("top guess within 0.5 m, 5 deg", Percent(m.guess_shares.within_0_5m_5deg));
  html += Row("top guess within 5 m, 10 deg", Percent(m.guess_shares.within_5m_10deg));
  if (const auto& r = m.object_reconstruction) {
    html += Row("objects within 0.15 m of the truth",
                std::to_string(r->within) + " / " + std::to_string(r->eligible) + " (" +
                    std::to_string(r->map_objects) + " map objects, " + std::to_string(r->ghosts) +
                    " ghosts)");
  }
  html += Row("mapping", std::to_string(result.mapping.frames) + " frames, " +
                             std::to_string(result.mapping.keyframes) + " keyframes, " +
                             std::to_string(result.mapping.objects) + " objects, path " +
                             Value(result.mapping.path_length_m, "%.1f m"));
  html += Row("SLAM error while mapping (the map's distortion)",
              "median " + Value(result.mapping.slam_error_m_p50, "%.3f m") + ", max " +
                  Value(result.mapping.slam_error_m_max, "%.3f m") + " / " +
                  Value(result.mapping.slam_error_deg_max, "%.2f deg") + ", " +
                  std::to_string(result.mapping.slam_loop_closures) + " loop closures");
  return html + "</table>\n";
}

}  // namespace

// `sessions:` runs: each later session, and relocalization against both maps.
std::string SessionsTable(const RunResult& result) {
  std::string html =
      "<table><tr><th>session</th><th>keyframes (added / known views)</th><th>objects "
      "(re-estimated / retired / added)</th><th>moved objects seen: at the new place / left at "
      "the old (within " +
      Value(kSessionObjectRadiusM, "%.2f") + " m)</th></tr>\n";
  for (const LaterSessionStats& s : result.sessions) {
    html += "<tr><td>" + XmlEscape(s.name) + "</td><td>" + std::to_string(s.keyframes) + " (" +
            std::to_string(s.keyframes_added) + " / " + std::to_string(s.skipped_known_view) +
            ")</td><td>" + std::to_string(s.objects) + " (" +
            std::to_string(s.objects_reestimated) + " / " + std::to_string(s.objects_retired) +
            " / " + std::to_string(s.objects_added) + ")</td><td>" +
            std::to_string(s.moved_objects) + ": " + std::to_string(s.moved_at_new_place) + " / " +
            std::to_string(s.moved_left_at_old_place) + "</td></tr>\n";
  }
  html += "</table>\n";
  if (!result.first_session_map) return html;
  const FirstSessionMapMetrics& first = *result.first_session_map;
  html +=
      "<table><tr><th>relocalization against</th><th>success</th><th>wrong accepts</th>"
      "<th>top guess within 5 m</th></tr>\n";
  html += "<tr><td>the map after every session</td><td>" + Percent(result.metrics.success_rate) +
          "</td><td>" + Percent(result.metrics.wrong_accept_rate) + "</td><td>" +
          Percent(result.metrics.guess_shares.within_5m) + "</td></tr>\n";
  html += "<tr><td>the first session's map</td><td>" + Percent(first.success_rate) + "</td><td>" +
          Percent(first.wrong_accept_rate) + "</td><td>" + Percent(first.shares.within_5m) +
          "</td></tr>\n</table>\n";
  return html;
}

std::string ReportHtml(const RunResult& result, const TopView& view) {
  std::string html =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
      "<meta charset=\"utf-8\"/>\n<title>vireloc report: " +
      XmlEscape(result.scenario) +
      "</title>\n<style>\nbody { font-family: sans-serif; margin: 24px; color: #222; }\n"
      "table { border-collapse: collapse; margin: 8px 0 16px 0; }\n"
      "th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; font-size: 13px; }\n"
      "tr.pass td { background: #e6f4ea; } tr.fail td { background: #fde8e8; } tr.expected td { "
      "background: #fff4d6; }\n"
      ".plots { display: flex; flex-wrap: wrap; gap: 16px; }\n</style>\n</head>\n<body>\n";
  html += "<h1>vireloc run: " + XmlEscape(result.scenario) + "</h1>\n";
  html += std::string("<p class=\"verdict\">") +
          (result.AllThresholdsPass() ? "All thresholds hold." : "A threshold failed.") + "</p>\n";
  html += "<h2>Summary</h2>\n" + Headline(result);
  html += "<h2>Thresholds</h2>\n" + ThresholdTable(result);
  if (!result.sessions.empty()) html += "<h2>Mapping sessions</h2>\n" + SessionsTable(result);
  html += "<h2>Error distributions</h2>\n<div class=\"plots\">\n<div>" + GuessPlot(result) +
          "</div>\n<div>" + FinalPlot(result) + "</div>\n<div>" + CredibilityPlot(result) +
          "</div>\n</div>\n";
  html +=
      "<h2>Map (top view)</h2>\n<p>Dark cells: the LiDAR map's obstacles (2D: occupied grid "
      "cells; 3D: the point cloud's points 0.3-4 m above the floor, in 0.5 m cells). Blue "
      "line: mapping path. Dots: relocalization attempts at their true pose, coloured by the "
      "top guess error (green &#8804; 0.25 m, light green &#8804; 0.5 m, orange &#8804; 5 m, "
      "red beyond or none); a line joins each to its guess; black outline: localized after "
      "the LiDAR stage. Light blue discs: the object map. Crosses (object runs): the true "
      "centres of the objects detected in enough mapping frames: green when a map object of "
      "their label lies within 0.15 m, orange with a line to the farther one they were "
      "matched with, red when none was.</p>\n";
  html += TopViewSvg(view);
  if (!result.notes.empty()) {
    html += "<h2>Notes</h2>\n<ul>\n";
    for (const std::string& note : result.notes) html += "<li>" + XmlEscape(note) + "</li>\n";
    html += "</ul>\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace vireloc::sim
