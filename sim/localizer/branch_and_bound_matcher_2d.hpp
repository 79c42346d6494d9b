// Exhaustive-but-pruned search for the pose of a 2D scan in a probability grid:
// every angle on a fine step and every integer cell offset inside a window around
// a guess, scored as the mean probability under the scan points, pruned by the
// upper bounds of the max-grid pyramid (multi-resolution branch-and-bound, as in
// Cartographer's fast correlative scan matcher). Returns the best cell-exact
// candidate; sub-cell refinement is ceres_scan_refiner_2d's job.
//
// The score it maximises carries a prior on the distance from the guess,
// score * exp(-(w_t * d_m^2 + w_r * dyaw_rad^2)), the form of Cartographer's
// real-time correlative matcher (translation/rotation_delta_cost_weight). Why: a
// seeded matcher is told "the robot is near here"; without the prior, a scan down
// a featureless corridor matches almost equally well anywhere along its axis and
// the plain maximum picks an aliased pose metres away from a good guess (issue 5:
// corridor attempt 2, 5.26 m off from a 0.39 m guess). The default weights are
// small (about -10 % at the 5 m window edge) so a real match anywhere in the
// window still wins against a worse one near the guess.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/localizer/probability_grid_2d.hpp"

namespace vireloc::sim {

struct BranchAndBoundOptions2D {
  double linear_window_m = 5.0;     // search x and y in guess +- this
  double angular_window_rad = 0.5235987755982988;  // search yaw in guess +- this (30 deg)
  // Candidates whose bound is below this are never expanded; the answer must beat it.
  double prune_score = 0.5;
  // The angular step moves a point at the scan's 90th-percentile range by about one
  // cell (Cartographer's rule), clamped to [min, max]: the few farthest points
  // would otherwise force hundreds of extra angles that refinement does not need.
  double min_angular_step_rad = 0.0017453292519943296;  // 0.1 deg
  double max_angular_step_rad = 0.0174532925199432958;  // 1 deg
  // The prior (see the file comment); 0 switches it off. Per m^2 and per rad^2.
  double translation_delta_cost_weight = 0.004;
  double rotation_delta_cost_weight = 0.1;
};

struct GridPose2D {
  double x_m = 0.0;  // of the base B in the grid frame G
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct BranchAndBoundResult2D {
  bool found = false;       // a leaf beat prune_score
  GridPose2D pose_GB;       // the best leaf (found only)
  double score = 0.0;       // its score, without the prior
  double prior_score = 0.0;  // its score with the prior (what the search maximised)
  double best_leaf_score = 0.0;  // best cell-exact score (no prior) evaluated, found or not
  long long candidates_scored = 0;  // work done, for benchmarks and tests
};

// points_B: scan points in the base frame's floor plane (metres). guess_GB: the
// centre of the search window.
BranchAndBoundResult2D MatchBranchAndBound2D(const MaxGridPyramid2D& pyramid,
                                             double resolution_m,
                                             const std::vector<Eigen::Vector2d>& points_B,
                                             const GridPose2D& guess_GB,
                                             const BranchAndBoundOptions2D& options);

}  // namespace vireloc::sim
