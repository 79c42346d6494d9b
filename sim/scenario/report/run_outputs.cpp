// WriteRunOutputs (scenario_runner.hpp): the files of a finished run.
#include <cstdio>
#include <filesystem>

#include "sim/scenario/evaluation/guesses_csv.hpp"
#include "sim/scenario/report/html_report.hpp"
#include "sim/scenario/report/tum_trajectory.hpp"
#include "sim/scenario/scenario_runner.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

Status WriteText(const fs::path& path, const std::string& text) {
  return WriteFileAtomically(path.string(), std::vector<std::uint8_t>(text.begin(), text.end()));
}

OccupancyImage ToImage(const GridMap& grid) {
  OccupancyImage image;
  image.width_cells = grid.width_cells();
  image.height_cells = grid.height_cells();
  image.resolution_m = grid.resolution_m();
  image.origin_W = {grid.origin_x_m(), grid.origin_y_m()};
  image.values = grid.values();
  return image;
}

TopView MakeTopView(const RunResult& result, const GridMap* grid, const ObjectMap& objects,
                    const Polyline2d& mapping_path_W) {
  TopView view;
  Eigen::Vector2d low(1e9, 1e9), high(-1e9, -1e9);
  const auto extend = [&](const Eigen::Vector2d& p_W) {
    low = low.cwiseMin(p_W);
    high = high.cwiseMax(p_W);
  };
  if (grid && grid->width_cells() > 0) {
    view.grid = ToImage(*grid);
    extend(view.grid->origin_W);
    extend(view.grid->origin_W +
           grid->resolution_m() * Eigen::Vector2d(grid->width_cells(), grid->height_cells()));
  }
  for (const Eigen::Vector2d& p_W : mapping_path_W) extend(p_W);
  for (const AttemptRecord& attempt : result.attempts)
    extend(attempt.X_MB_true.translation().head<2>());
  if (low.x() > high.x()) low = high = Eigen::Vector2d::Zero();
  view.bounds = {low - Eigen::Vector2d(1, 1), high + Eigen::Vector2d(1, 1)};
  view.mapping_path_W = mapping_path_W;
  for (const MapObject& object : objects.objects()) {
    view.objects.push_back({object.ellipsoid.center_W.head<2>(),
                            object.ellipsoid.semi_axes_m.head<2>().maxCoeff(), object.label});
  }
  if (const auto& reconstruction = result.metrics.object_reconstruction) {
    for (const ReconstructionMetrics::Entry& entry : reconstruction->entries) {
      TopViewTruth truth;
      truth.center_W = entry.true_center_W_m.head<2>();
      const bool matched = entry.map_object_id >= 0;
      if (matched) truth.matched_W = (entry.true_center_W_m + entry.center_error_W_m).head<2>();
      truth.within = entry.within;
      char outcome[48], span[48];
      if (matched)
        std::snprintf(outcome, sizeof outcome, "%.2f m off", entry.center_error_m);
      else
        std::snprintf(outcome, sizeof outcome, "not mapped");
      std::snprintf(span, sizeof span, ", seen over %.0f deg", entry.view_span_deg);
      truth.caption = entry.name + ": " + outcome + span;
      view.true_objects.push_back(truth);
    }
  }
  for (const AttemptRecord& attempt : result.attempts) {
    TopViewAttempt marker;
    marker.true_W = attempt.X_MB_true.translation().head<2>();
    marker.error_m = attempt.top_guess.position_m;
    if (attempt.X_WB_top_guess) marker.guess_W = attempt.X_WB_top_guess->translation().head<2>();
    marker.success = attempt.success;
    view.attempts.push_back(marker);
  }
  return view;
}

}  // namespace

Status WriteRunOutputs(const std::string& out_dir, const RunResult& result, const GridMap* grid,
                       const ObjectMap& objects, const Polyline2d& mapping_path_W) {
  const fs::path dir(out_dir);
  std::vector<StampedPose> truth, estimate;
  for (const AttemptRecord& attempt : result.attempts) {
    truth.push_back({attempt.time_s, attempt.X_MB_true});
    if (attempt.X_WB_final) estimate.push_back({attempt.time_s, *attempt.X_WB_final});
  }
  // summary.json last: once it is there, so are the others (each file is atomic, the
  // set is not), so a run killed while writing leaves no summary beside half its outputs.
  for (const Status& status :
       {WriteText(dir / "attempts.csv", AttemptsCsv(result.attempts)),
        WriteText(dir / "guesses.csv", GuessesCsv(result.attempts)),
        WriteTum((dir / "groundtruth.tum").string(), truth),
        WriteTum((dir / "estimate.tum").string(), estimate),
        WriteText(dir / "report.html",
                  ReportHtml(result, MakeTopView(result, grid, objects, mapping_path_W)))}) {
    if (!status.ok()) return status;
  }
  return WriteText(
      dir / "summary.json",
      SummaryJson(result).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace vireloc::sim
