// The 2D primary-localizer stand-in (Cartographer-like): verifies the add-on's
// pose guesses against an occupancy grid with the current 2D scan. For each guess,
// in order: branch-and-bound over a window around it (default +-5 m, +-30 deg),
// Ceres refinement, and acceptance when the match score reaches min_score. The
// first accepted guess wins. It never reads ground truth: only the map, the scan
// and the guesses.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/localizer/branch_and_bound_matcher_2d.hpp"
#include "sim/localizer/ceres_scan_refiner_2d.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/primary_localizer.hpp"

namespace vireloc::sim {

struct GridLocalizerOptions2D {
  BranchAndBoundOptions2D search;  // window, prune score, angular step
  CeresRefineOptions2D refine;
  int pyramid_levels = 7;        // coarsest block is 2^(levels-1) cells wide
  double min_score = 0.55;       // accept when the refined mean probability reaches this
  // Scan thinning: branch-and-bound scores every candidate with every point, so it
  // gets a sparser set; refinement and the acceptance score use the denser one.
  double search_voxel_size_m = 0.15;
  double refine_voxel_size_m = 0.05;
  double max_point_range_m = 30.0;
  int min_points = 20;           // fewer matched points than this: not found
  // Map occupancy -> matching probability: clamp to [floor, ceiling]; unknown cells
  // and outside the map score unknown_probability.
  float floor_probability = 0.1f;
  float ceiling_probability = 0.9f;
  float unknown_probability = 0.1f;
};

// Empty when valid, else "grid_localizer.<field> = <value>: <rule>".
std::string ValidateGridLocalizerOptions(const GridLocalizerOptions2D& options);

class GridLocalizer2D final : public PrimaryLocalizer {
 public:
  // Precomputes the matching grids of `map` (copied). Errors: invalid options or
  // an invalid map (GridMap::Validate).
  static Result<std::unique_ptr<GridLocalizer2D>> Create(const GridMap& map,
                                                         const GridLocalizerOptions2D& options);
  // Loads a ROS map_server YAML + PGM (vireloc::LoadGridMap) and calls Create.
  static Result<std::unique_ptr<GridLocalizer2D>> Load(const std::string& yaml_path,
                                                       const GridLocalizerOptions2D& options);
  ~GridLocalizer2D() override;

  // See PrimaryLocalizer. guesses_X_WB are read as planar poses (x, y, yaw); the
  // returned X_WB lies on the floor plane (z = 0). Thread-safe (const, no state).
  Result<PrimaryLocalization> Localize(const std::vector<Pose>& guesses_X_WB,
                                       const LidarPoints& scan) const override;
  std::string Name() const override { return "grid_2d"; }

  const GridMap& map() const;
  const GridLocalizerOptions2D& options() const;

 private:
  struct Impl;
  explicit GridLocalizer2D(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc::sim
