// Builds the 2D occupancy grid a Cartographer-like robot navigates on, from 2D
// LiDAR scans taken at known mapping poses: each ray marks the cells it crosses as
// missed and its end cell as hit, in log-odds, at most one update per cell and
// scan. The result is an SDK GridMap (ROS map_server values: -1 unknown, 0..100
// occupancy percent) saved and loaded with vireloc/grid_map.hpp.
// Mapping poses come from the mapping session (the primary SLAM's own pose); how
// they were obtained is not this file's business.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vireloc/frames.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/primary_localizer.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct OccupancyGridOptions2D {
  double resolution_m = 0.05;
  double hit_probability = 0.7;   // posterior of a cell a ray ended in
  double miss_probability = 0.4;  // posterior of a cell a ray crossed
  double min_probability = 0.12;  // clamp, so one wrong scan can always be undone
  double max_probability = 0.97;
  double max_range_m = 30.0;  // returns farther than this are ignored
  double margin_m = 1.0;      // free border around everything seen
};

// Empty when valid, else "occupancy_grid.<field> = <value>: <rule>".
std::string ValidateOccupancyGridOptions(const OccupancyGridOptions2D& options);

class OccupancyGridBuilder2D {
 public:
  explicit OccupancyGridBuilder2D(const OccupancyGridOptions2D& options) : options_(options) {}

  // Remembers one scan taken with the base at X_WB (the points are projected onto
  // the floor plane of W). Rays are cast in Build, once the map extent is known.
  void AddScan(const Pose& X_WB, const LidarPoints& scan);
  int ScanCount() const { return static_cast<int>(scans_.size()); }

  // Rasterises every scan added so far into a grid covering all sensor origins and
  // returns plus the margin, origin yaw 0. Error on invalid options or no scans.
  Result<GridMap> Build() const;

 private:
  struct PlanarScan {
    Eigen::Vector2d origin_W;
    std::vector<Eigen::Vector2d> returns_W;
  };
  OccupancyGridOptions2D options_;
  std::vector<PlanarScan> scans_;
};

}  // namespace vireloc::sim
