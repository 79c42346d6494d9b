// The run's output files without the simulator: TUM trajectories, summary.json,
// attempts.csv, the SVG plots and report.html.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "sim/scenario/evaluation/run_result.hpp"
#include "sim/scenario/report/html_report.hpp"
#include "sim/scenario/report/svg_plot.hpp"
#include "sim/scenario/report/tum_trajectory.hpp"
#include "tests/sim/scenario/xml_check.hpp"

namespace vireloc::sim {
namespace {

using testing::XmlProblem;

RunResult SampleResult(bool kidnap) {
  RunResult result;
  result.scenario = "sample <&>";
  result.seed = 3;
  result.features = FeatureMode::kBoth;
  result.kidnap = kidnap;
  result.mapping_path_W = {{0, 0}, {10, 0}};
  for (int i = 0; i < 5; ++i) {
    AttemptRecord attempt;
    attempt.index = i;
    attempt.time_s = i;
    attempt.X_MB_true = PlanarPose(i, 1, 0.1 * i);
    attempt.top_guess = {0.3 * i, 2.0};
    attempt.best_of_top_k = {0.1 * i, 1.0};
    attempt.top_point_guess = {0.5 * i, 2.0};
    attempt.top_object_guess = i == 4 ? PoseError{} : PoseError{0.2 * i, 1.0};
    attempt.final_error = i < 3 ? PoseError{0.05, 0.5} : PoseError{};
    attempt.success = i < 3;
    attempt.accepted_rank = i < 3 ? 0 : -1;
    if (kidnap) attempt.baseline_error = PoseError{7.0, 30.0};
    result.attempts.push_back(attempt);
  }
  result.metrics = ComputeMetrics(result.attempts, result.features);
  result.thresholds = EvaluateThresholds(
      result.metrics, {{"success_rate", ">=", 0.5, ""}, {"guess_error_m.p50", "<", 0.1, ""}});
  result.timing_ms["mapping"] = 12.5;
  result.baseline_seeding = kidnap ? "map origin" : "";
  return result;
}

TEST_CASE("TUM lines round-trip", "[scenario][outputs]") {
  std::vector<StampedPose> poses = {{0.5, PlanarPose(1, 2, 0.3)}, {1.5, PlanarPose(-3, 4, -2.0)}};
  const std::string text = FormatTum(poses);
  std::istringstream lines(text);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  CHECK(header[0] == '#');
  // t x y z qx qy qz qw; a yaw of 0.3 rad is qz = sin(0.15), qw = cos(0.15).
  std::istringstream fields(first);
  double t, x, y, z, qx, qy, qz, qw;
  REQUIRE(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw);
  CHECK(t == 0.5);
  CHECK(x == 1.0);
  CHECK(y == 2.0);
  CHECK(qz == Approx(std::sin(0.15)).margin(1e-8));
  CHECK(qw == Approx(std::cos(0.15)).margin(1e-8));
  const auto parsed = ParseTum(text, "x.tum");
  REQUIRE(parsed.ok());
  REQUIRE(parsed->size() == 2);
  CHECK(YawOf((*parsed)[1].X_WB) == Approx(-2.0).margin(1e-8));
  CHECK((*parsed)[1].X_WB.translation().x() == Approx(-3.0));
  const auto bad = ParseTum("1 2 3\n", "bad.tum");
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.message(), Catch::Contains("bad.tum: line 1"));
}

TEST_CASE("summary.json holds the contract's fields", "[scenario][outputs]") {
  const nlohmann::json summary = SummaryJson(SampleResult(true));
  for (const char* key : {"scenario", "seed", "attempts", "success_rate", "guess_error_m", "final_error_m",
                          "thresholds", "timing", "shares", "baseline"}) {
    INFO(key);
    CHECK(summary.contains(key));
  }
  CHECK(summary["attempts"] == 5);
  CHECK(summary["success_rate"].get<double>() == Approx(0.6));
  CHECK(summary["guess_error_m"]["p50"].get<double>() == Approx(0.6));
  CHECK(summary["final_error_m"]["max"].is_null());  // two attempts never localized
  CHECK(summary["shares"]["within_0_5m_5deg"].get<double>() == Approx(0.4));
  CHECK(summary["thresholds"][0]["pass"] == true);
  CHECK(summary["thresholds"][1]["pass"] == false);
  CHECK(summary["thresholds"][1]["limit"] == 0.1);
  CHECK(summary["all_thresholds_pass"] == false);
  CHECK(summary["baseline"]["success_rate"] == 0.0);
  CHECK(summary["timing"]["mapping_ms"] == 12.5);
  CHECK_FALSE(SummaryJson(SampleResult(false)).contains("baseline"));
}

TEST_CASE("attempts.csv has a header and one row per attempt", "[scenario][outputs]") {
  const RunResult result = SampleResult(false);
  const std::string csv = AttemptsCsv(result.attempts);
  std::istringstream lines(csv);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  REQUIRE(rows.size() == 6);
  const auto columns = [](const std::string& row) { return std::count(row.begin(), row.end(), ',') + 1; };
  for (const std::string& row : rows) CHECK(columns(row) == columns(rows[0]));
  CHECK(rows[0].rfind("attempt,t_s,true_x_m", 0) == 0);
  CHECK(rows[2].rfind("1,1.0000,1.0000,1.0000,5.7296,0,0.3000,2.0000,0.1000", 0) == 0);
}

// The cells of `row` (a CSV line without quoting) keyed by the header's names.
std::map<std::string, std::string> CellsByName(const std::string& header, const std::string& row) {
  std::map<std::string, std::string> cells;
  std::stringstream names(header), values(row);
  std::string name, value;
  while (std::getline(names, name, ',')) {
    if (!std::getline(values, value, ',')) value.clear();
    cells[name] = value;
  }
  return cells;
}

TEST_CASE("attempts.csv says what each attempt's guesses rest on", "[scenario][outputs]") {
  RunResult result = SampleResult(false);
  AttemptRecord& with = result.attempts[1];
  with.top_point_guess_matches = 87;
  with.top_object_guess_mean_iou = 0.625;
  with.top_object_guess_inliers = 4;
  with.usable_detections = 6;
  with.map_objects_in_view = 5;
  with.top_point_guess_inliers = 41;
  std::istringstream lines(AttemptsCsv(result.attempts));
  std::string header, row0, row1;
  std::getline(lines, header);
  std::getline(lines, row0);
  std::getline(lines, row1);
  const auto filled = CellsByName(header, row1);
  CHECK(filled.at("top_point_guess_matches") == "87");
  CHECK(filled.at("top_object_guess_mean_iou") == "0.6250");
  CHECK(filled.at("top_object_guess_inliers") == "4");
  CHECK(filled.at("usable_detections") == "6");
  CHECK(filled.at("map_objects_in_view") == "5");
  CHECK(filled.at("top_point_guess_inliers") == "41");
  // No guess, not evaluated: empty cells; no usable detection is a count, 0.
  const auto none = CellsByName(header, row0);
  CHECK(none.at("top_point_guess_matches").empty());
  CHECK(none.at("top_object_guess_mean_iou").empty());
  CHECK(none.at("top_object_guess_inliers").empty());
  CHECK(none.at("usable_detections") == "0");
  CHECK(none.at("map_objects_in_view").empty());
  CHECK(none.at("top_point_guess_inliers").empty());
}

TEST_CASE("CDF and top-view SVGs are well-formed", "[scenario][outputs]") {
  const std::string cdf = CdfSvg("guess <error>", "m", {{"a & b", "#f00", {0.1, 0.5, kMissing}}}, 1.0);
  CHECK(XmlProblem(cdf) == "");
  CHECK_THAT(cdf, Catch::Contains("guess &lt;error&gt;"));
  CHECK_THAT(cdf, Catch::Contains("<path d=\"M60.00,330.00"));
  TopView view;
  view.bounds = {{-5, -5}, {5, 5}};
  OccupancyImage grid;
  grid.width_cells = 4;
  grid.height_cells = 2;
  grid.resolution_m = 1.0;
  grid.origin_W = {-2, -1};
  grid.values = {100, 100, 0, -1, 0, 100, 0, 0};
  view.grid = grid;
  view.mapping_path_W = {{0, 0}, {3, 0}};
  view.objects.push_back({{1, 1}, 0.5, "chair"});
  view.attempts.push_back({{0, 1}, Eigen::Vector2d(0.2, 1), 0.2, true});
  view.attempts.push_back({{2, 1}, std::nullopt, kMissing, false});
  view.true_objects.push_back({{1, 1}, Eigen::Vector2d(1.05, 1), true, "desk_1: 0.05 m off"});
  view.true_objects.push_back({{-3, 2}, Eigen::Vector2d(-2, 2), false, "desk_2 <1 m off>"});
  view.true_objects.push_back({{3, -3}, std::nullopt, false, "chair_1: not mapped"});
  const std::string top = TopViewSvg(view, 100);
  CHECK(XmlProblem(top) == "");
  // The true objects: one cross each, a line only to the map object that is off.
  CHECK_THAT(top, Catch::Contains("desk_2 &lt;1 m off&gt;"));
  for (const char* color : {"#2ca02c", "#ff7f0e", "#d62728"})
    CHECK_THAT(top, Catch::Contains(color));
  CHECK(top.find("stroke=\"#ff7f0e\" stroke-width=\"1.5\"") != std::string::npos);
  CHECK(top.find("stroke=\"#2ca02c\" stroke-width=\"1.5\"") == std::string::npos);
  // Two occupied runs: cells 0-1 of row 0 and cell 1 of row 1.
  CHECK(std::count(top.begin(), top.end(), 'z') >= 2);
  CHECK_THAT(top, Catch::Contains(ErrorColor(0.2)));
  CHECK(ErrorColor(kMissing) == ErrorColor(9.0));
  CHECK(ErrorColor(0.2) != ErrorColor(0.4));
}

TEST_CASE("report.html is self-contained and well-formed", "[scenario][outputs]") {
  for (bool kidnap : {false, true}) {
    const RunResult result = SampleResult(kidnap);
    TopView view;
    view.bounds = {{-1, -1}, {11, 3}};
    view.mapping_path_W = result.mapping_path_W;
    const std::string html = ReportHtml(result, view);
    CHECK(XmlProblem(html) == "");
    CHECK(html.find("<script") == std::string::npos);
    CHECK(html.find("http://") == html.find("http://www.w3.org"));  // only namespaces
    CHECK(html.find("src=") == std::string::npos);
    CHECK_THAT(html, Catch::Contains("sample &lt;&amp;&gt;"));
    CHECK_THAT(html, Catch::Contains("FAIL"));
    CHECK(std::count(html.begin(), html.end(), '<') > 50);
    const bool shows_baseline = html.find("without add-on") != std::string::npos;
    CHECK(shows_baseline == kidnap);
  }
}

TEST_CASE("the XML checker itself rejects broken markup", "[scenario][outputs]") {
  CHECK(XmlProblem("<a><b></a></b>") != "");
  CHECK(XmlProblem("<a x=\"1></a>") != "");
  CHECK(XmlProblem("<a>&nbsp;</a>") != "");
  CHECK(XmlProblem("<a>") != "");
  CHECK(XmlProblem("<a><b/>&amp;</a>") == "");
}

}  // namespace
}  // namespace vireloc::sim
