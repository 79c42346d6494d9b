// Sub-cell refinement of a 2D scan pose against a probability grid: a Ceres
// least-squares fit that pushes every scan point up the bicubic-interpolated
// probability surface, softly tied to the starting pose (Cartographer's
// scan-to-grid fit). Also the continuous match score the localizer accepts on.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/localizer/branch_and_bound_matcher_2d.hpp"
#include "sim/localizer/probability_grid_2d.hpp"

namespace vireloc::sim {

struct CeresRefineOptions2D {
  double occupied_space_weight = 1.0;
  double translation_weight = 0.1;  // per metre away from the start
  double rotation_weight = 0.1;     // per radian away from the start
  int max_iterations = 25;
};

// The refined pose of B in G, started from start_GB. Returns start_GB when the
// solver makes no usable step.
GridPose2D RefineScanPose2D(const ProbabilityGrid2D& grid,
                            const std::vector<Eigen::Vector2d>& points_B,
                            const GridPose2D& start_GB, const CeresRefineOptions2D& options);

// Mean bicubic-interpolated probability under the scan points at pose_GB, in [0, 1].
double InterpolatedScore2D(const ProbabilityGrid2D& grid,
                           const std::vector<Eigen::Vector2d>& points_B,
                           const GridPose2D& pose_GB);

}  // namespace vireloc::sim
