#include "sim/localizer/ceres_scan_refiner_2d.hpp"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/localizer/dense_solver_options.hpp"

namespace vireloc::sim {
namespace {

using Grid = ceres::Grid2D<float, 1>;
using Interpolator = ceres::BiCubicInterpolator<Grid>;

// Interpolation in cell units: sample (row, col) sits at the cell centre, so a
// point at x metres is at column x / resolution - 0.5.
struct GridSampler {
  explicit GridSampler(const ProbabilityGrid2D& grid)
      : resolution_m(grid.resolution_m()),
        data(grid.data(), 0, grid.height(), 0, grid.width()),
        interpolator(data) {}
  double resolution_m;
  Grid data;
  Interpolator interpolator;

  template <typename T>
  T Probability(const T& x_m, const T& y_m) const {
    T p;
    interpolator.Evaluate(y_m / resolution_m - 0.5, x_m / resolution_m - 0.5, &p);
    return p;
  }
};

struct OccupiedSpaceCost {
  const GridSampler* sampler;
  const std::vector<Eigen::Vector2d>* points_B;
  double weight;

  template <typename T>
  bool operator()(const T* const pose, T* residuals) const {
    const T c = cos(pose[2]);
    const T s = sin(pose[2]);
    for (std::size_t i = 0; i < points_B->size(); ++i) {
      const Eigen::Vector2d& p = (*points_B)[i];
      const T x = c * p.x() - s * p.y() + pose[0];
      const T y = s * p.x() + c * p.y() + pose[1];
      residuals[i] = weight * (1.0 - sampler->Probability(x, y));
    }
    return true;
  }
};

struct PriorCost {
  double x, y, yaw, translation_weight, rotation_weight;
  template <typename T>
  bool operator()(const T* const pose, T* residuals) const {
    residuals[0] = translation_weight * (pose[0] - x);
    residuals[1] = translation_weight * (pose[1] - y);
    residuals[2] = rotation_weight * (pose[2] - yaw);
    return true;
  }
};

}  // namespace

GridPose2D RefineScanPose2D(const ProbabilityGrid2D& grid,
                            const std::vector<Eigen::Vector2d>& points_B,
                            const GridPose2D& start_GB, const CeresRefineOptions2D& options) {
  if (points_B.empty()) return start_GB;
  const GridSampler sampler(grid);
  double pose[3] = {start_GB.x_m, start_GB.y_m, start_GB.yaw_rad};
  ceres::Problem problem;
  // Weighted by 1/sqrt(n) so the prior's pull does not depend on the point count.
  const double weight = options.occupied_space_weight / std::sqrt(static_cast<double>(points_B.size()));
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<OccupiedSpaceCost, ceres::DYNAMIC, 3>(
          new OccupiedSpaceCost{&sampler, &points_B, weight}, static_cast<int>(points_B.size())),
      nullptr, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost, 3, 3>(new PriorCost{
                               start_GB.x_m, start_GB.y_m, start_GB.yaw_rad,
                               options.translation_weight, options.rotation_weight}),
                           nullptr, pose);
  const ceres::Solver::Options solver = DenseSolverOptions(options.max_iterations);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable() || !std::isfinite(pose[0]) || !std::isfinite(pose[1]) ||
      !std::isfinite(pose[2])) {
    return start_GB;
  }
  return {pose[0], pose[1], pose[2]};
}

double InterpolatedScore2D(const ProbabilityGrid2D& grid,
                           const std::vector<Eigen::Vector2d>& points_B,
                           const GridPose2D& pose_GB) {
  if (points_B.empty()) return 0.0;
  const GridSampler sampler(grid);
  const double c = std::cos(pose_GB.yaw_rad);
  const double s = std::sin(pose_GB.yaw_rad);
  const double width_m = grid.width() * grid.resolution_m();
  const double height_m = grid.height() * grid.resolution_m();
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points_B) {
    const double x = c * p.x() - s * p.y() + pose_GB.x_m;
    const double y = s * p.x() + c * p.y() + pose_GB.y_m;
    // Outside the map the interpolator would repeat the edge; the map says "unknown".
    const bool inside = x >= 0.0 && y >= 0.0 && x < width_m && y < height_m;
    sum += inside ? std::clamp(sampler.Probability(x, y), 0.0, 1.0) : grid.outside();
  }
  return sum / static_cast<double>(points_B.size());
}

}  // namespace vireloc::sim
