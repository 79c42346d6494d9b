// A 2D occupancy grid map in the ROS map_server convention, and its PGM + YAML files.
//
// The grid is what the robot's LiDAR SLAM navigates on. Each cell holds an occupancy
// value like ROS nav_msgs/OccupancyGrid: -1 unknown, 0 (free) .. 100 (occupied),
// intermediate values are occupancy probabilities in percent. Planners (mapping paths)
// and occupancy-grid builders (from LiDAR scans) both use this type; it knows nothing
// about either.
//
// Frames: W is the map (world) frame. G is the grid frame: its origin is the outer
// corner of cell (0, 0), x along columns, y along rows. X_WG = (origin x, origin y,
// origin yaw) as in the map_server YAML `origin: [x, y, yaw]`. Cell (col, row) covers
// [col, col+1) x [row, row+1) * resolution_m in G. Row 0 is the lowest y (as in
// OccupancyGrid); the PGM image stores the highest row first, load/save flip it.
//
// Thread-safety: const methods may run concurrently; mutation needs exclusive access.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc {

// One cell index. col in [0, width_cells), row in [0, height_cells).
struct GridCell {
  int col = 0;
  int row = 0;
  // Spelled out: a defaulted comparison needs C++20, and the API is C++17.
  bool operator==(const GridCell& other) const { return col == other.col && row == other.row; }
  bool operator!=(const GridCell& other) const { return !(*this == other); }
};

enum class CellState { kFree, kOccupied, kUnknown };

// How the PGM pixel values map to occupancy (map_server `mode`).
//   kTrinary: p > occupied_thresh -> 100, p < free_thresh -> 0, else -1.
//   kScale:   as trinary, but between the thresholds the value is scaled to 1..99.
//   kRaw:     the pixel value is the occupancy value; 255 (and > 100) means unknown.
// p = (255 - pixel) / 255, or pixel / 255 when negate is set.
enum class MapMode { kTrinary, kScale, kRaw };

class GridMap {
 public:
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  GridMap() = default;
  // A map of width x height cells, all set to `fill`. Origin X_WG at (x, y, yaw).
  // Invalid sizes or resolution give an empty map; check with Validate().
  GridMap(int width_cells, int height_cells, double resolution_m, double origin_x_m = 0.0,
          double origin_y_m = 0.0, double origin_yaw_rad = 0.0, std::int8_t fill = kUnknown);

  // Ok if sizes > 0, resolution > 0 and finite, thresholds in [0, 1] with free < occupied.
  Status Validate() const;

  int width_cells() const { return width_cells_; }
  int height_cells() const { return height_cells_; }
  double resolution_m() const { return resolution_m_; }
  double origin_x_m() const { return origin_x_m_; }
  double origin_y_m() const { return origin_y_m_; }
  double origin_yaw_rad() const { return origin_yaw_rad_; }
  // Thresholds on the occupancy probability (value / 100) used by State().
  double occupied_thresh() const { return occupied_thresh_; }
  double free_thresh() const { return free_thresh_; }
  void SetThresholds(double occupied_thresh, double free_thresh);

  bool Contains(GridCell cell) const {
    return cell.col >= 0 && cell.row >= 0 && cell.col < width_cells_ && cell.row < height_cells_;
  }
  std::size_t Index(GridCell cell) const {
    return static_cast<std::size_t>(cell.row) * width_cells_ + cell.col;
  }
  // Raw occupancy value (-1 or 0..100). The cell must be inside the map.
  std::int8_t value(GridCell cell) const { return values_[Index(cell)]; }
  void set_value(GridCell cell, std::int8_t value) { values_[Index(cell)] = value; }
  // Row-major, row 0 first; size width * height.
  const std::vector<std::int8_t>& values() const { return values_; }
  std::vector<std::int8_t>& mutable_values() { return values_; }

  // Free if value/100 <= free_thresh, occupied if >= occupied_thresh, else unknown.
  CellState State(GridCell cell) const;

  // The cell containing a point p_W (metres in W); nullopt outside the map.
  std::optional<GridCell> WorldToCell(const Eigen::Vector2d& p_W) const;
  // Same without the bounds check (may return cells outside the map).
  GridCell WorldToCellUnchecked(const Eigen::Vector2d& p_W) const;
  // The centre of a cell in W, metres.
  Eigen::Vector2d CellCenter(GridCell cell) const;
  // Corners of the map's extent in W (the four corners of the cell rectangle).
  std::vector<Eigen::Vector2d> CornersW() const;

 private:
  int width_cells_ = 0;
  int height_cells_ = 0;
  double resolution_m_ = 0.0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double origin_yaw_rad_ = 0.0;
  double occupied_thresh_ = 0.65;
  double free_thresh_ = 0.196;
  std::vector<std::int8_t> values_;
};

// Loads a map_server YAML (keys: image, resolution, origin, negate, occupied_thresh,
// free_thresh, optional mode) and its image (binary PGM P5, or any 8-bit image OpenCV
// reads, e.g. PNG). The image path is relative to the YAML's folder unless absolute.
// Strict: a missing file, an unknown/duplicate/missing key, a bad value, a truncated or
// wrong-sized PGM gives an error naming the file, field, value and rule.
Result<GridMap> LoadGridMap(const std::string& yaml_path);

struct GridMapSaveOptions {
  // kTrinary writes 0 (occupied), 254 (free), 205 (unknown) and intermediate values as
  // 255 - 255 * p (reloaded through the thresholds); kRaw writes the values themselves
  // (255 = unknown) and reloads bit-exactly. kScale is not a save mode (treated as trinary).
  MapMode mode = MapMode::kTrinary;
};

// Writes `<yaml_path>` and the PGM beside it (same stem, .pgm), each atomically.
Status SaveGridMap(const GridMap& map, const std::string& yaml_path,
                   const GridMapSaveOptions& options = {});

}  // namespace vireloc
