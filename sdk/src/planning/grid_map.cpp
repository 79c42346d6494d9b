#include "vireloc/grid_map.hpp"

#include <cmath>

namespace vireloc {

GridMap::GridMap(int width_cells, int height_cells, double resolution_m, double origin_x_m,
                 double origin_y_m, double origin_yaw_rad, std::int8_t fill)
    : origin_x_m_(origin_x_m), origin_y_m_(origin_y_m), origin_yaw_rad_(origin_yaw_rad) {
  const bool valid = width_cells > 0 && height_cells > 0 && std::isfinite(resolution_m) &&
                     resolution_m > 0.0;
  if (!valid) return;
  width_cells_ = width_cells;
  height_cells_ = height_cells;
  resolution_m_ = resolution_m;
  values_.assign(static_cast<std::size_t>(width_cells) * height_cells, fill);
}

Status GridMap::Validate() const {
  if (width_cells_ <= 0 || height_cells_ <= 0) {
    return Status::Error("grid map: size " + std::to_string(width_cells_) + " x " +
                         std::to_string(height_cells_) + " cells: must be positive");
  }
  if (!(resolution_m_ > 0.0) || !std::isfinite(resolution_m_)) {
    return Status::Error("grid map: resolution = " + std::to_string(resolution_m_) +
                         ": must be a positive finite number");
  }
  if (!std::isfinite(origin_x_m_) || !std::isfinite(origin_y_m_) ||
      !std::isfinite(origin_yaw_rad_)) {
    return Status::Error("grid map: origin must be finite");
  }
  if (!(free_thresh_ >= 0.0 && occupied_thresh_ <= 1.0 && free_thresh_ < occupied_thresh_)) {
    return Status::Error("grid map: free_thresh = " + std::to_string(free_thresh_) +
                         ", occupied_thresh = " + std::to_string(occupied_thresh_) +
                         ": must satisfy 0 <= free_thresh < occupied_thresh <= 1");
  }
  if (values_.size() != static_cast<std::size_t>(width_cells_) * height_cells_) {
    return Status::Error("grid map: " + std::to_string(values_.size()) + " values for " +
                         std::to_string(width_cells_) + " x " + std::to_string(height_cells_) +
                         " cells");
  }
  return Status::Ok();
}

void GridMap::SetThresholds(double occupied_thresh, double free_thresh) {
  occupied_thresh_ = occupied_thresh;
  free_thresh_ = free_thresh;
}

CellState GridMap::State(GridCell cell) const {
  const std::int8_t v = value(cell);
  if (v < 0 || v > 100) return CellState::kUnknown;
  const double p = v / 100.0;
  if (p >= occupied_thresh_) return CellState::kOccupied;
  if (p <= free_thresh_) return CellState::kFree;
  return CellState::kUnknown;
}

GridCell GridMap::WorldToCellUnchecked(const Eigen::Vector2d& p_W) const {
  // p_G = X_WG^-1 * p_W.
  const double dx = p_W.x() - origin_x_m_;
  const double dy = p_W.y() - origin_y_m_;
  const double c = std::cos(origin_yaw_rad_), s = std::sin(origin_yaw_rad_);
  const double gx = c * dx + s * dy;
  const double gy = -s * dx + c * dy;
  return GridCell{static_cast<int>(std::floor(gx / resolution_m_)),
                  static_cast<int>(std::floor(gy / resolution_m_))};
}

std::optional<GridCell> GridMap::WorldToCell(const Eigen::Vector2d& p_W) const {
  if (!std::isfinite(p_W.x()) || !std::isfinite(p_W.y()) || resolution_m_ <= 0.0) {
    return std::nullopt;
  }
  const GridCell cell = WorldToCellUnchecked(p_W);
  if (!Contains(cell)) return std::nullopt;
  return cell;
}

Eigen::Vector2d GridMap::CellCenter(GridCell cell) const {
  const double gx = (cell.col + 0.5) * resolution_m_;
  const double gy = (cell.row + 0.5) * resolution_m_;
  const double c = std::cos(origin_yaw_rad_), s = std::sin(origin_yaw_rad_);
  return Eigen::Vector2d(origin_x_m_ + c * gx - s * gy, origin_y_m_ + s * gx + c * gy);
}

std::vector<Eigen::Vector2d> GridMap::CornersW() const {
  const double w = width_cells_ * resolution_m_, h = height_cells_ * resolution_m_;
  const double c = std::cos(origin_yaw_rad_), s = std::sin(origin_yaw_rad_);
  std::vector<Eigen::Vector2d> corners;
  for (const auto& [gx, gy] : {std::pair{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}}) {
    corners.emplace_back(origin_x_m_ + c * gx - s * gy, origin_y_m_ + s * gx + c * gy);
  }
  return corners;
}

}  // namespace vireloc
