#include "planning/path_metrics.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <unordered_map>

namespace vireloc::internal {
namespace {

constexpr double kTurnMinRad = 30.0 * M_PI / 180.0;  // a turn turns at least this much
constexpr double kTurningStepRad = 2.0 * M_PI / 180.0;  // a pose-to-pose change that is turning
constexpr double kTurnMergeM = 0.5;  // turning stretches closer than this are one turn

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

void CountRotation(const MappingPath& path, PathMetrics* metrics) {
  bool in_turn = false;
  double turn_rad = 0.0, straight_m = 0.0;
  auto finish_turn = [&] {
    if (in_turn && turn_rad >= kTurnMinRad) ++metrics->turns;
    in_turn = false;
    turn_rad = 0.0;
  };
  for (std::size_t i = 1; i < path.poses.size(); ++i) {
    const PathPose& a = path.poses[i - 1];
    const PathPose& b = path.poses[i];
    const double step_m = (b.p_W() - a.p_W()).norm();
    const double dyaw = std::abs(WrapAngle(b.yaw_rad - a.yaw_rad));
    metrics->length_m += step_m;
    metrics->total_rotation_rad += dyaw;
    if (dyaw > kTurningStepRad) {
      in_turn = true;
      turn_rad += dyaw;
      straight_m = 0.0;
    } else {
      straight_m += step_m;
      if (straight_m >= kTurnMergeM) finish_turn();
    }
  }
  finish_turn();
}

// Path cells rasterized on the map grid, then a distance transform: a cell is covered
// when its centre is within the radius of a path cell centre.
cv::Mat CoveredMask(const InflationLayer& layer, const MappingPath& path, double radius_m) {
  const GridMap& map = layer.map();
  cv::Mat not_path(map.height_cells(), map.width_cells(), CV_8U, cv::Scalar(255));
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const GridCell a = map.WorldToCellUnchecked(path.poses[i].p_W());
    const GridCell b = map.WorldToCellUnchecked(path.poses[i + 1 < path.poses.size() ? i + 1 : i].p_W());
    cv::line(not_path, cv::Point(a.col, a.row), cv::Point(b.col, b.row), cv::Scalar(0), 1, cv::LINE_8);
  }
  cv::Mat distance_px;
  cv::distanceTransform(not_path, distance_px, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::Mat covered;
  cv::threshold(distance_px, covered, radius_m / map.resolution_m(), 255, cv::THRESH_BINARY_INV);
  covered.convertTo(covered, CV_8U);
  return covered;
}

void CountCoverage(const InflationLayer& layer, const MappingPath& path, double radius_m,
                   PathMetrics* metrics) {
  const GridMap& map = layer.map();
  const cv::Mat covered = CoveredMask(layer, path, radius_m);
  const int start_component = layer.Component(path.poses.front().p_W());
  std::size_t reachable = 0, reachable_covered = 0;
  for (int row = 0; row < map.height_cells(); ++row) {
    const auto* covered_row = covered.ptr<std::uint8_t>(row);
    for (int col = 0; col < map.width_cells(); ++col) {
      const GridCell cell{col, row};
      const bool is_covered = covered_row[col] != 0;
      if (map.State(cell) == CellState::kFree) {
        ++metrics->free_cells;
        if (is_covered) ++metrics->covered_free_cells;
      }
      if (start_component >= 0 && layer.Component(cell) == start_component) {
        ++reachable;
        if (is_covered) ++reachable_covered;
      }
    }
  }
  metrics->coverage_fraction =
      metrics->free_cells ? static_cast<double>(metrics->covered_free_cells) / metrics->free_cells : 0.0;
  metrics->reachable_coverage_fraction =
      reachable ? static_cast<double>(reachable_covered) / reachable : 0.0;
}

// Stamps each cell (of half the coverage radius) with the arc length of the first visit;
// driving through a stamped cell much later is repeated length.
double RepeatedLength(const MappingPath& path, double radius_m) {
  const double cell_m = std::max(1e-3, 0.5 * radius_m);
  std::unordered_map<std::int64_t, double> first_visit_m;
  double s_m = 0.0, repeated_m = 0.0;
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const double step_m = i ? (path.poses[i].p_W() - path.poses[i - 1].p_W()).norm() : 0.0;
    s_m += step_m;
    const auto cx = static_cast<std::int64_t>(std::floor(path.poses[i].x_m / cell_m));
    const auto cy = static_cast<std::int64_t>(std::floor(path.poses[i].y_m / cell_m));
    const std::int64_t key = (cx << 32) ^ (cy & 0xffffffff);
    const auto [it, inserted] = first_visit_m.emplace(key, s_m);
    if (!inserted && s_m - it->second > 3.0 * radius_m) repeated_m += step_m;
  }
  return repeated_m;
}

}  // namespace

PathMetrics ComputePathMetrics(const InflationLayer& layer, const MappingPath& path,
                               double coverage_radius_m) {
  PathMetrics metrics;
  metrics.coverage_radius_m = coverage_radius_m;
  if (path.poses.empty()) return metrics;
  CountRotation(path, &metrics);
  CountCoverage(layer, path, coverage_radius_m, &metrics);
  metrics.repeated_length_m = RepeatedLength(path, coverage_radius_m);
  double min_clearance_m = std::numeric_limits<double>::max();
  for (const PathPose& pose : path.poses) {
    min_clearance_m = std::min(min_clearance_m, layer.ObstacleDistanceM(pose.p_W()));
  }
  metrics.min_clearance_m = min_clearance_m;
  return metrics;
}

Status CheckPathSafe(const InflationLayer& layer, const MappingPath& path) {
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const Eigen::Vector2d p = path.poses[i].p_W();
    const Eigen::Vector2d q = i + 1 < path.poses.size() ? path.poses[i + 1].p_W() : p;
    if (!layer.SegmentSafe(p, q)) {
      std::string where;
      for (const PathSegment& segment : path.segments) {
        if (i >= segment.first_pose && i <= segment.last_pose) {
          where = std::string(" (") + SegmentReasonName(segment.reason) + " " + segment.detail + ")";
        }
      }
      return Status::Error("internal check: path step " + std::to_string(i) + " from (" +
                           std::to_string(p.x()) + ", " + std::to_string(p.y()) + ") to (" +
                           std::to_string(q.x()) + ", " + std::to_string(q.y()) + ")" + where +
                           " enters the inflated obstacles");
    }
  }
  return Status::Ok();
}

}  // namespace vireloc::internal
