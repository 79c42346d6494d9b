#include "sim/world/generator/reachable_area.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world/floor_plan_mesh.hpp"

namespace vireloc::sim {
namespace {

Bounds2d PolygonBounds(const std::vector<Eigen::Vector2d>& polygon_m) {
  Bounds2d bounds;
  bounds.min_m = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  bounds.max_m = -bounds.min_m;
  for (const Eigen::Vector2d& p : polygon_m) {
    bounds.min_m = bounds.min_m.cwiseMin(p);
    bounds.max_m = bounds.max_m.cwiseMax(p);
  }
  return bounds;
}

FreeCells EmptyCells(const Bounds2d& bounds, double cell_m) {
  FreeCells cells;
  cells.bounds = bounds;
  cells.cell_m = cell_m;
  const Eigen::Vector2d extent = bounds.max_m - bounds.min_m;
  cells.columns = std::max(1, static_cast<int>(std::floor(extent.x() / cell_m)));
  cells.rows = std::max(1, static_cast<int>(std::floor(extent.y() / cell_m)));
  cells.free.assign(static_cast<std::size_t>(cells.columns) * cells.rows, 0);
  return cells;
}

// The disc stays on the floor: its centre and 8 rim points are inside the polygon.
bool DiscOnFloor(const std::vector<Eigen::Vector2d>& polygon_m, const Eigen::Vector2d& p_m,
                 double radius_m) {
  if (!PolygonContains(polygon_m, p_m)) return false;
  for (int i = 0; i < 8; ++i) {
    const double angle = i * 3.14159265358979323846 / 4.0;
    if (!PolygonContains(polygon_m,
                         p_m + radius_m * Eigen::Vector2d(std::cos(angle), std::sin(angle)))) {
      return false;
    }
  }
  return true;
}

void BlockAround(const OrientedBox& box, double radius_m, FreeCells& cells) {
  const double reach_m = 0.5 * box.size_m.head<2>().norm() + radius_m;
  const auto index = [&](double value, double origin) {
    return static_cast<int>(std::floor((value - origin) / cells.cell_m));
  };
  const int c0 = std::max(0, index(box.center_m.x() - reach_m, cells.bounds.min_m.x()));
  const int c1 =
      std::min(cells.columns - 1, index(box.center_m.x() + reach_m, cells.bounds.min_m.x()));
  const int r0 = std::max(0, index(box.center_m.y() - reach_m, cells.bounds.min_m.y()));
  const int r1 =
      std::min(cells.rows - 1, index(box.center_m.y() + reach_m, cells.bounds.min_m.y()));
  for (int row = r0; row <= r1; ++row) {
    for (int column = c0; column <= c1; ++column) {
      if (box.FootprintDistance(cells.Center(column, row)) <= radius_m) {
        cells.free[static_cast<std::size_t>(row) * cells.columns + column] = 0;
      }
    }
  }
}

}  // namespace

Eigen::Vector2d FreeCells::Center(int column, int row) const {
  return bounds.min_m + cell_m * Eigen::Vector2d(column + 0.5, row + 0.5);
}

FreeCells RasterizeFreeCells(const std::vector<Eigen::Vector2d>& floor_polygon_m,
                             const std::vector<OrientedBox>& obstacles, double radius_m,
                             double cell_m) {
  FreeCells cells = EmptyCells(PolygonBounds(floor_polygon_m), cell_m);
  for (int row = 0; row < cells.rows; ++row) {
    for (int column = 0; column < cells.columns; ++column) {
      cells.free[static_cast<std::size_t>(row) * cells.columns + column] =
          DiscOnFloor(floor_polygon_m, cells.Center(column, row), radius_m) ? 1 : 0;
    }
  }
  for (const OrientedBox& box : obstacles) {
    if (box.z_max_m() > FreeSpace::kMinObstacleTop_m &&
        box.z_min_m < FreeSpace::kMaxObstacleBottom_m) {
      BlockAround(box, radius_m, cells);
    }
  }
  return cells;
}

FreeCells SampleFreeCells(const Bounds2d& bounds, double cell_m,
                          const std::function<bool(const Eigen::Vector2d&)>& is_free) {
  FreeCells cells = EmptyCells(bounds, cell_m);
  for (int row = 0; row < cells.rows; ++row) {
    for (int column = 0; column < cells.columns; ++column) {
      cells.free[static_cast<std::size_t>(row) * cells.columns + column] =
          is_free(cells.Center(column, row)) ? 1 : 0;
    }
  }
  return cells;
}

ReachReport MeasureReach(const FreeCells& cells, const Eigen::Vector2d& start_m) {
  ReachReport report;
  const double cell_area_m2 = cells.cell_m * cells.cell_m;
  std::vector<int> component(cells.free.size(), -1);
  const Eigen::Vector2d offset = (start_m - cells.bounds.min_m) / cells.cell_m;
  const int start_column = static_cast<int>(std::floor(offset.x()));
  const int start_row = static_cast<int>(std::floor(offset.y()));
  const bool start_inside =
      start_column >= 0 && start_column < cells.columns && start_row >= 0 && start_row < cells.rows;
  const std::size_t start = start_inside
                                ? static_cast<std::size_t>(start_row) * cells.columns + start_column
                                : cells.free.size();
  report.start_free = start_inside && cells.free[start] != 0;
  // Flood the start's part first (component 0), then every other part in cell order.
  std::vector<std::size_t> order;
  if (report.start_free) order.push_back(start);
  for (std::size_t i = 0; i < cells.free.size(); ++i) order.push_back(i);
  int next = 0;
  std::vector<std::size_t> stack;
  for (const std::size_t seed : order) {
    if (!cells.free[seed] || component[seed] >= 0) continue;
    const int id = next++;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    std::size_t count = 0;
    stack.assign(1, seed);
    component[seed] = id;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int row = static_cast<int>(i / cells.columns),
                column = static_cast<int>(i % cells.columns);
      sum += cells.Center(column, row);
      ++count;
      const int neighbours[4][2] = {
          {column - 1, row}, {column + 1, row}, {column, row - 1}, {column, row + 1}};
      for (const auto& n : neighbours) {
        if (n[0] < 0 || n[0] >= cells.columns || n[1] < 0 || n[1] >= cells.rows) continue;
        const std::size_t j = static_cast<std::size_t>(n[1]) * cells.columns + n[0];
        if (cells.free[j] && component[j] < 0) {
          component[j] = id;
          stack.push_back(j);
        }
      }
    }
    const double area_m2 = count * cell_area_m2;
    report.free_m2 += area_m2;
    if (id == 0 && report.start_free) {
      report.reachable_m2 = area_m2;
    } else {
      report.pockets.push_back({sum / static_cast<double>(count), area_m2});
    }
  }
  std::stable_sort(report.pockets.begin(), report.pockets.end(),
                   [](const FreePocket& a, const FreePocket& b) { return a.area_m2 > b.area_m2; });
  return report;
}

}  // namespace vireloc::sim
