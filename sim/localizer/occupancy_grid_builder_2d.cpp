#include "sim/localizer/occupancy_grid_builder_2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace vireloc::sim {
namespace {

double LogOdds(double p) { return std::log(p / (1.0 - p)); }

std::string Broken(const std::string& field, double value, const std::string& rule) {
  std::ostringstream out;
  out << "occupancy_grid." << field << " = " << value << ": " << rule;
  return out.str();
}

// Cells of the straight line from a to b (grid cells, inclusive), in order from a.
// Integer stepping through every cell the segment touches (Amanatides-Woo).
template <typename Visit>
void TraverseCells(const Eigen::Vector2d& a_cells, const Eigen::Vector2d& b_cells, Visit visit) {
  int col = static_cast<int>(std::floor(a_cells.x()));
  int row = static_cast<int>(std::floor(a_cells.y()));
  const int end_col = static_cast<int>(std::floor(b_cells.x()));
  const int end_row = static_cast<int>(std::floor(b_cells.y()));
  const Eigen::Vector2d d = b_cells - a_cells;
  const int step_col = d.x() > 0 ? 1 : -1;
  const int step_row = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_delta_col = d.x() != 0.0 ? std::abs(1.0 / d.x()) : inf;
  const double t_delta_row = d.y() != 0.0 ? std::abs(1.0 / d.y()) : inf;
  double t_col = d.x() != 0.0
                     ? ((step_col > 0 ? col + 1 - a_cells.x() : a_cells.x() - col) * t_delta_col)
                     : inf;
  double t_row = d.y() != 0.0
                     ? ((step_row > 0 ? row + 1 - a_cells.y() : a_cells.y() - row) * t_delta_row)
                     : inf;
  const int max_steps = std::abs(end_col - col) + std::abs(end_row - row);
  for (int step = 0; step <= max_steps; ++step) {
    visit(col, row);
    if (col == end_col && row == end_row) return;
    if (t_col < t_row) {
      col += step_col;
      t_col += t_delta_col;
    } else {
      row += step_row;
      t_row += t_delta_row;
    }
  }
}

}  // namespace

std::string ValidateOccupancyGridOptions(const OccupancyGridOptions2D& o) {
  if (!(o.resolution_m > 0.0 && o.resolution_m <= 10.0)) {
    return Broken("resolution_m", o.resolution_m, "must be in (0, 10]");
  }
  if (!(o.hit_probability > 0.5 && o.hit_probability < 1.0)) {
    return Broken("hit_probability", o.hit_probability, "must be in (0.5, 1)");
  }
  if (!(o.miss_probability > 0.0 && o.miss_probability < 0.5)) {
    return Broken("miss_probability", o.miss_probability, "must be in (0, 0.5)");
  }
  if (!(o.min_probability > 0.0 && o.min_probability < 0.5)) {
    return Broken("min_probability", o.min_probability, "must be in (0, 0.5)");
  }
  if (!(o.max_probability > 0.5 && o.max_probability < 1.0)) {
    return Broken("max_probability", o.max_probability, "must be in (0.5, 1)");
  }
  if (!(o.max_range_m > 0.0) || !std::isfinite(o.max_range_m)) {
    return Broken("max_range_m", o.max_range_m, "must be finite and > 0");
  }
  if (!(o.margin_m >= 0.0) || !std::isfinite(o.margin_m)) {
    return Broken("margin_m", o.margin_m, "must be finite and >= 0");
  }
  return {};
}

void OccupancyGridBuilder2D::AddScan(const Pose& X_WB, const LidarPoints& scan) {
  const Pose X_WL = X_WB * scan.X_BL;
  PlanarScan planar;
  planar.origin_W = X_WL.translation().head<2>();
  for (const Eigen::Vector3d& p_L : scan.points_L) {
    if (!p_L.allFinite() || p_L.norm() > options_.max_range_m) continue;
    planar.returns_W.push_back((X_WL * p_L).head<2>());
  }
  scans_.push_back(std::move(planar));
}

Result<GridMap> OccupancyGridBuilder2D::Build() const {
  if (std::string problem = ValidateOccupancyGridOptions(options_); !problem.empty()) {
    return Status::Error(problem);
  }
  if (scans_.empty()) return Status::Error("occupancy grid: no scans were added");
  Eigen::Vector2d lo = scans_.front().origin_W;
  Eigen::Vector2d hi = lo;
  for (const PlanarScan& scan : scans_) {
    lo = lo.cwiseMin(scan.origin_W);
    hi = hi.cwiseMax(scan.origin_W);
    for (const Eigen::Vector2d& p_W : scan.returns_W) {
      lo = lo.cwiseMin(p_W);
      hi = hi.cwiseMax(p_W);
    }
  }
  const double res = options_.resolution_m;
  lo -= Eigen::Vector2d::Constant(options_.margin_m);
  hi += Eigen::Vector2d::Constant(options_.margin_m);
  const int width = static_cast<int>(std::ceil((hi.x() - lo.x()) / res)) + 1;
  const int height = static_cast<int>(std::ceil((hi.y() - lo.y()) / res)) + 1;
  if (static_cast<long long>(width) * height > 400'000'000LL) {
    return Status::Error("occupancy grid: " + std::to_string(width) + " x " +
                         std::to_string(height) + " cells: larger than 4e8 cells");
  }

  const std::size_t cells = static_cast<std::size_t>(width) * height;
  std::vector<float> log_odds(cells, 0.0f);
  std::vector<std::uint8_t> observed(cells, 0);
  std::vector<int> touched_in_scan(cells, -1);  // last scan that updated the cell
  const float hit = static_cast<float>(LogOdds(options_.hit_probability));
  const float miss = static_cast<float>(LogOdds(options_.miss_probability));
  const float lo_clamp = static_cast<float>(LogOdds(options_.min_probability));
  const float hi_clamp = static_cast<float>(LogOdds(options_.max_probability));
  auto update = [&](std::size_t index, float delta) {
    log_odds[index] = std::clamp(log_odds[index] + delta, lo_clamp, hi_clamp);
    observed[index] = 1;
  };
  auto to_cells = [&](const Eigen::Vector2d& p_W) { return Eigen::Vector2d((p_W - lo) / res); };

  for (int s = 0; s < static_cast<int>(scans_.size()); ++s) {
    const PlanarScan& scan = scans_[s];
    // Hits first, so a cell both hit and crossed in one scan counts as hit.
    for (const Eigen::Vector2d& p_W : scan.returns_W) {
      const Eigen::Vector2d c = to_cells(p_W);
      const std::size_t index =
          static_cast<std::size_t>(std::floor(c.y())) * width + static_cast<std::size_t>(std::floor(c.x()));
      if (touched_in_scan[index] == s) continue;
      touched_in_scan[index] = s;
      update(index, hit);
    }
    const Eigen::Vector2d origin_cells = to_cells(scan.origin_W);
    for (const Eigen::Vector2d& p_W : scan.returns_W) {
      TraverseCells(origin_cells, to_cells(p_W), [&](int col, int row) {
        const std::size_t index = static_cast<std::size_t>(row) * width + col;
        if (touched_in_scan[index] == s) return;
        touched_in_scan[index] = s;
        update(index, miss);
      });
    }
  }

  GridMap map(width, height, res, lo.x(), lo.y(), 0.0, GridMap::kUnknown);
  std::vector<std::int8_t>& values = map.mutable_values();
  for (std::size_t i = 0; i < cells; ++i) {
    if (!observed[i]) continue;
    const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(log_odds[i])));
    values[i] = static_cast<std::int8_t>(std::lround(100.0 * p));
  }
  return map;
}

}  // namespace vireloc::sim
