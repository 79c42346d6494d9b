// Synthetic grid maps for the planning tests, and brute-force checks that do not use
// the planner's own code (so a planner bug cannot hide behind a shared helper).
#pragma once

#include <cmath>
#include <unordered_map>
#include <vector>

#include "vireloc/grid_map.hpp"
#include "vireloc/mapping_path.hpp"

namespace vireloc::test {

// A free room of width x height metres (origin at its corner), walls 0.1 m thick.
inline GridMap Room(double width_m, double height_m, double resolution_m = 0.05) {
  const int w = static_cast<int>(std::lround(width_m / resolution_m));
  const int h = static_cast<int>(std::lround(height_m / resolution_m));
  GridMap map(w, h, resolution_m, 0.0, 0.0, 0.0, GridMap::kFree);
  const int wall = std::max(1, static_cast<int>(std::lround(0.1 / resolution_m)));
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      if (col < wall || row < wall || col >= w - wall || row >= h - wall) {
        map.set_value(GridCell{col, row}, GridMap::kOccupied);
      }
    }
  }
  return map;
}

// Marks the axis-aligned box [x0, x1] x [y0, y1] (metres, origin 0) with `value`.
inline void FillBox(GridMap* map, double x0, double y0, double x1, double y1,
                    std::int8_t value = GridMap::kOccupied) {
  for (int row = 0; row < map->height_cells(); ++row) {
    for (int col = 0; col < map->width_cells(); ++col) {
      const Eigen::Vector2d c = map->CellCenter(GridCell{col, row});
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) map->set_value(GridCell{col, row}, value);
    }
  }
}

inline void FillDisc(GridMap* map, double cx, double cy, double radius_m) {
  for (int row = 0; row < map->height_cells(); ++row) {
    for (int col = 0; col < map->width_cells(); ++col) {
      const Eigen::Vector2d c = map->CellCenter(GridCell{col, row});
      if ((c - Eigen::Vector2d(cx, cy)).norm() <= radius_m) map->set_value(GridCell{col, row}, GridMap::kOccupied);
    }
  }
}

// Distance from p_W to the nearest occupied or unknown cell centre (brute force over a window).
inline double NearestObstacleM(const GridMap& map, const Eigen::Vector2d& p_W, double window_m) {
  const int reach = static_cast<int>(std::ceil(window_m / map.resolution_m())) + 1;
  const GridCell c = map.WorldToCellUnchecked(p_W);
  double best = window_m + 1.0;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const GridCell cell{c.col + dc, c.row + dr};
      if (!map.Contains(cell)) {
        continue;
      }
      if (map.State(cell) == CellState::kFree) continue;
      best = std::min(best, (map.CellCenter(cell) - p_W).norm());
    }
  }
  return best;
}

// Fraction of free cells whose centre is within radius_m of a path point (path sampled
// every resolution / 2 along its poses), computed with a plain spatial hash.
inline double BruteForceCoverage(const GridMap& map, const MappingPath& path, double radius_m) {
  const double bucket_m = radius_m;
  std::unordered_map<long long, std::vector<Eigen::Vector2d>> buckets;
  auto key = [&](double x, double y) {
    return (static_cast<long long>(std::floor(x / bucket_m)) << 32) ^
           (static_cast<long long>(std::floor(y / bucket_m)) & 0xffffffffLL);
  };
  for (std::size_t i = 0; i + 1 < path.poses.size() || i == 0; ++i) {
    const Eigen::Vector2d a = path.poses[i].p_W();
    const Eigen::Vector2d b = i + 1 < path.poses.size() ? path.poses[i + 1].p_W() : a;
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * map.resolution_m()))));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
      buckets[key(p.x(), p.y())].push_back(p);
    }
    if (path.poses.size() == 1) break;
  }
  std::size_t free = 0, covered = 0;
  for (int row = 0; row < map.height_cells(); ++row) {
    for (int col = 0; col < map.width_cells(); ++col) {
      if (map.State(GridCell{col, row}) != CellState::kFree) continue;
      ++free;
      const Eigen::Vector2d c = map.CellCenter(GridCell{col, row});
      bool hit = false;
      for (int dx = -1; dx <= 1 && !hit; ++dx) {
        for (int dy = -1; dy <= 1 && !hit; ++dy) {
          const auto it = buckets.find(key(c.x() + dx * bucket_m, c.y() + dy * bucket_m));
          if (it == buckets.end()) continue;
          for (const auto& p : it->second) {
            if ((p - c).norm() <= radius_m) {
              hit = true;
              break;
            }
          }
        }
      }
      covered += hit;
    }
  }
  return free ? static_cast<double>(covered) / free : 0.0;
}

}  // namespace vireloc::test
