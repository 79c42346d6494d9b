#include "planning/inflation_layer.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace vireloc::internal {

InflationLayer::InflationLayer(const GridMap& map, const InflationOptions& options)
    : map_(map), options_(options) {
  cos_ = std::cos(map.origin_yaw_rad());
  sin_ = std::sin(map.origin_yaw_rad());
  inverse_resolution_ = 1.0 / map.resolution_m();
  const int w = map.width_cells(), h = map.height_cells();
  // One cell of obstacle border around the map: the robot must not leave the map.
  cv::Mat free_mask(h + 2, w + 2, CV_8U, cv::Scalar(0));
  for (int row = 0; row < h; ++row) {
    auto* out = free_mask.ptr<std::uint8_t>(row + 1);
    for (int col = 0; col < w; ++col) out[col + 1] = IsObstacle(GridCell{col, row}) ? 0 : 255;
  }
  cv::Mat distance_px;
  cv::distanceTransform(free_mask, distance_px, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  clearance_m_.assign(static_cast<std::size_t>(w) * h, 0.0f);
  cost_.assign(static_cast<std::size_t>(w) * h, 1.0f);
  const double decay_m = std::max(1e-6, options.decay_m);
  cv::Mat safe(h, w, CV_8U, cv::Scalar(0));
  const float res = static_cast<float>(map.resolution_m());
  const float radius = static_cast<float>(options.robot_radius_m);
  for (int row = 0; row < h; ++row) {
    const float* in = distance_px.ptr<float>(row + 1) + 1;
    auto* safe_row = safe.ptr<std::uint8_t>(row);
    for (int col = 0; col < w; ++col) {
      const float clearance = std::max(0.0f, (in[col] - 1.0f) * res);
      const std::size_t i = static_cast<std::size_t>(row) * w + col;
      clearance_m_[i] = clearance;
      safe_row[col] = clearance >= radius ? 1 : 0;
      if (safe_row[col]) cost_[i] = static_cast<float>(std::exp(-(clearance - radius) / decay_m));
    }
  }
  cv::Mat labels;
  cv::connectedComponents(safe, labels, 8, CV_32S);
  component_.assign(static_cast<std::size_t>(w) * h, -1);
  for (int row = 0; row < h; ++row) {
    const int* in = labels.ptr<int>(row);
    const auto* safe_row = safe.ptr<std::uint8_t>(row);
    for (int col = 0; col < w; ++col) {
      if (safe_row[col]) component_[static_cast<std::size_t>(row) * w + col] = in[col];
    }
  }
}

bool InflationLayer::IsObstacle(GridCell cell) const {
  const CellState state = map_.State(cell);
  return state == CellState::kOccupied ||
         (options_.unknown_is_obstacle && state == CellState::kUnknown);
}

bool InflationLayer::IsSafe(const Eigen::Vector2d& p_W) const {
  const auto cell = CellOf(p_W);
  return cell && clearance_m_[map_.Index(*cell)] >= options_.robot_radius_m;
}

double InflationLayer::Cost(const Eigen::Vector2d& p_W) const {
  const auto cell = CellOf(p_W);
  return cell ? cost_[map_.Index(*cell)] : 1.0;
}

// Exact grid traversal (Amanatides & Woo): every cell the segment touches is checked, so
// any piece of a safe segment is safe too (sampling could miss a clipped corner). When
// the segment passes exactly through a cell corner both side cells are checked.
bool InflationLayer::SegmentSafe(const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W) const {
  if (!IsSafe(a_W) || !IsSafe(b_W)) return false;
  auto to_grid = [&](const Eigen::Vector2d& p) {
    const double dx = p.x() - map_.origin_x_m(), dy = p.y() - map_.origin_y_m();
    return Eigen::Vector2d((cos_ * dx + sin_ * dy) * inverse_resolution_,
                           (-sin_ * dx + cos_ * dy) * inverse_resolution_);
  };
  const Eigen::Vector2d a = to_grid(a_W), b = to_grid(b_W);
  int col = static_cast<int>(std::floor(a.x())), row = static_cast<int>(std::floor(a.y()));
  const int end_col = static_cast<int>(std::floor(b.x())), end_row = static_cast<int>(std::floor(b.y()));
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const int step_col = dx > 0 ? 1 : -1, step_row = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t_max_x = dx != 0 ? (step_col > 0 ? col + 1 - a.x() : a.x() - col) / std::abs(dx) : kInf;
  double t_max_y = dy != 0 ? (step_row > 0 ? row + 1 - a.y() : a.y() - row) / std::abs(dy) : kInf;
  const double t_delta_x = dx != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = dy != 0 ? 1.0 / std::abs(dy) : kInf;
  const int max_steps = std::abs(end_col - col) + std::abs(end_row - row) + 1;
  // Passing within 1e-6 cells of a corner counts as through it, so a segment and any
  // piece of it (whose rounding differs) always see the same cells.
  const double corner_tolerance_t = 1e-6 / std::max(1e-12, std::hypot(dx, dy));
  for (int i = 0; i <= max_steps; ++i) {
    if (!IsSafe(GridCell{col, row})) return false;
    if (col == end_col && row == end_row) return true;
    if (t_max_x < t_max_y - corner_tolerance_t) {
      col += step_col;
      t_max_x += t_delta_x;
    } else if (t_max_y < t_max_x - corner_tolerance_t) {
      row += step_row;
      t_max_y += t_delta_y;
    } else {  // through a corner
      if (!IsSafe(GridCell{col + step_col, row}) || !IsSafe(GridCell{col, row + step_row})) return false;
      col += step_col;
      row += step_row;
      t_max_x += t_delta_x;
      t_max_y += t_delta_y;
    }
    if (t_max_x > 1.0 + 1e-12 && t_max_y > 1.0 + 1e-12 && (col != end_col || row != end_row)) {
      // Rounding left us beside the end cell: check it and stop.
      return IsSafe(GridCell{end_col, end_row}) && IsSafe(GridCell{col, row});
    }
  }
  return IsSafe(GridCell{end_col, end_row});
}

int InflationLayer::Component(const Eigen::Vector2d& p_W) const {
  const auto cell = CellOf(p_W);
  return cell ? Component(*cell) : -1;
}

std::optional<GridCell> InflationLayer::NearestSafeCell(const Eigen::Vector2d& p_W,
                                                        double max_distance_m) const {
  const GridCell center = map_.WorldToCellUnchecked(p_W);
  const int reach = static_cast<int>(std::ceil(max_distance_m / map_.resolution_m()));
  std::optional<GridCell> best;
  double best_m = max_distance_m;
  // Deterministic scan order; ties keep the first (lowest row, then column).
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const GridCell cell{center.col + dc, center.row + dr};
      if (!IsSafe(cell)) continue;
      const double d = (map_.CellCenter(cell) - p_W).norm();
      if (d <= best_m && (!best || d < best_m)) {
        best = cell;
        best_m = d;
      }
    }
  }
  return best;
}

double InflationLayer::ObstacleDistanceM(const Eigen::Vector2d& p_W) const {
  const auto cell = CellOf(p_W);
  if (!cell) return 0.0;
  return ClearanceM(*cell) + map_.resolution_m();
}

}  // namespace vireloc::internal
