#include "sim/localizer/grid_localizer_2d.hpp"

#include <cmath>
#include <sstream>

#include "sim/localizer/planar_scan_points.hpp"
#include "sim/localizer/probability_grid_2d.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

std::string Broken(const std::string& field, double value, const std::string& rule) {
  std::ostringstream out;
  out << "grid_localizer." << field << " = " << value << ": " << rule;
  return out.str();
}

double WrapAngle(double angle_rad) { return std::atan2(std::sin(angle_rad), std::cos(angle_rad)); }

}  // namespace

std::string ValidateGridLocalizerOptions(const GridLocalizerOptions2D& o) {
  if (!(o.search.linear_window_m >= 0.0 && o.search.linear_window_m <= 1000.0)) {
    return Broken("search.linear_window_m", o.search.linear_window_m, "must be in [0, 1000]");
  }
  if (!(o.search.angular_window_rad >= 0.0 && o.search.angular_window_rad <= kPi)) {
    return Broken("search.angular_window_rad", o.search.angular_window_rad, "must be in [0, pi]");
  }
  if (!(o.search.min_angular_step_rad > 1e-5 &&
        o.search.min_angular_step_rad <= o.search.max_angular_step_rad &&
        o.search.max_angular_step_rad <= 0.5)) {
    return Broken("search.min_angular_step_rad", o.search.min_angular_step_rad,
                  "must satisfy 1e-5 < min_angular_step_rad <= max_angular_step_rad <= 0.5");
  }
  if (!(o.search.prune_score >= 0.0 && o.search.prune_score < 1.0)) {
    return Broken("search.prune_score", o.search.prune_score, "must be in [0, 1)");
  }
  if (!(o.search.translation_delta_cost_weight >= 0.0 &&
        o.search.translation_delta_cost_weight <= 100.0)) {
    return Broken("search.translation_delta_cost_weight", o.search.translation_delta_cost_weight,
                  "must be in [0, 100]");
  }
  if (!(o.search.rotation_delta_cost_weight >= 0.0 &&
        o.search.rotation_delta_cost_weight <= 100.0)) {
    return Broken("search.rotation_delta_cost_weight", o.search.rotation_delta_cost_weight,
                  "must be in [0, 100]");
  }
  if (!(o.min_score > 0.0 && o.min_score <= 1.0)) {
    return Broken("min_score", o.min_score, "must be in (0, 1]");
  }
  if (o.search.prune_score > o.min_score) {
    return Broken("search.prune_score", o.search.prune_score, "must be <= min_score");
  }
  if (o.pyramid_levels < 1 || o.pyramid_levels > 12) {
    return Broken("pyramid_levels", o.pyramid_levels, "must be in [1, 12]");
  }
  if (!(o.search_voxel_size_m >= 0.0 && o.search_voxel_size_m < 10.0)) {
    return Broken("search_voxel_size_m", o.search_voxel_size_m, "must be in [0, 10)");
  }
  if (!(o.refine_voxel_size_m >= 0.0 && o.refine_voxel_size_m < 10.0)) {
    return Broken("refine_voxel_size_m", o.refine_voxel_size_m, "must be in [0, 10)");
  }
  if (!(o.max_point_range_m > 0.0)) {
    return Broken("max_point_range_m", o.max_point_range_m, "must be > 0");
  }
  if (o.min_points < 1) return Broken("min_points", o.min_points, "must be >= 1");
  if (!(o.floor_probability >= 0.0f && o.floor_probability < o.ceiling_probability &&
        o.ceiling_probability <= 1.0f)) {
    return Broken("floor_probability", o.floor_probability,
                  "must satisfy 0 <= floor_probability < ceiling_probability <= 1");
  }
  if (!(o.unknown_probability >= 0.0f && o.unknown_probability <= 1.0f)) {
    return Broken("unknown_probability", o.unknown_probability, "must be in [0, 1]");
  }
  return {};
}

struct GridLocalizer2D::Impl {
  Impl(const GridMap& m, const GridLocalizerOptions2D& o)
      : map(m),
        options(o),
        grid(map, o.floor_probability, o.ceiling_probability, o.unknown_probability),
        pyramid(grid, o.pyramid_levels) {}

  GridMap map;
  GridLocalizerOptions2D options;
  ProbabilityGrid2D grid;
  MaxGridPyramid2D pyramid;

  // X_WG from the map_server origin (x, y, yaw).
  GridPose2D WorldToGrid(const Pose& X_WB) const {
    const double c = std::cos(map.origin_yaw_rad());
    const double s = std::sin(map.origin_yaw_rad());
    const double dx = X_WB.translation().x() - map.origin_x_m();
    const double dy = X_WB.translation().y() - map.origin_y_m();
    return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(YawOf(X_WB) - map.origin_yaw_rad())};
  }
  Pose GridToWorld(const GridPose2D& pose_GB) const {
    const double c = std::cos(map.origin_yaw_rad());
    const double s = std::sin(map.origin_yaw_rad());
    return PlanarPose(map.origin_x_m() + c * pose_GB.x_m - s * pose_GB.y_m,
                      map.origin_y_m() + s * pose_GB.x_m + c * pose_GB.y_m,
                      WrapAngle(pose_GB.yaw_rad + map.origin_yaw_rad()));
  }
};

GridLocalizer2D::GridLocalizer2D(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GridLocalizer2D::~GridLocalizer2D() = default;

Result<std::unique_ptr<GridLocalizer2D>> GridLocalizer2D::Create(
    const GridMap& map, const GridLocalizerOptions2D& options) {
  if (std::string problem = ValidateGridLocalizerOptions(options); !problem.empty()) {
    return Status::Error(problem);
  }
  if (Status status = map.Validate(); !status.ok()) return status;
  return std::unique_ptr<GridLocalizer2D>(
      new GridLocalizer2D(std::make_unique<Impl>(map, options)));
}

Result<std::unique_ptr<GridLocalizer2D>> GridLocalizer2D::Load(
    const std::string& yaml_path, const GridLocalizerOptions2D& options) {
  Result<GridMap> map = LoadGridMap(yaml_path);
  if (!map.ok()) return map.status();
  return Create(*map, options);
}

Result<PrimaryLocalization> GridLocalizer2D::Localize(const std::vector<Pose>& guesses_X_WB,
                                                      const LidarPoints& scan) const {
  const GridLocalizerOptions2D& options = impl_->options;
  for (std::size_t i = 0; i < guesses_X_WB.size(); ++i) {
    if (!guesses_X_WB[i].matrix().allFinite()) {
      return Status::Error("grid_localizer: guesses_X_WB[" + std::to_string(i) +
                           "] is not finite");
    }
  }
  if (!scan.X_BL.matrix().allFinite()) return Status::Error("grid_localizer: scan.X_BL is not finite");

  PrimaryLocalization result;
  result.min_score = options.min_score;
  const std::vector<Eigen::Vector2d> points_B =
      PlanarPointsInBase(scan, options.max_point_range_m, options.refine_voxel_size_m);
  const std::vector<Eigen::Vector2d> search_points_B =
      PlanarPointsInBase(scan, options.max_point_range_m, options.search_voxel_size_m);
  if (static_cast<int>(points_B.size()) < options.min_points) {
    result.reason = "scan has " + std::to_string(points_B.size()) +
                    " usable points, needs >= " + std::to_string(options.min_points);
    return result;
  }
  if (guesses_X_WB.empty()) {
    result.reason = "no guesses";
    return result;
  }
  // Not found reports the best refined score; when no window even passed the
  // branch-and-bound bar, its best cell-exact score (then below prune_score).
  bool refined_any = false;
  double best_leaf_score = 0.0;
  for (std::size_t i = 0; i < guesses_X_WB.size(); ++i) {
    ++result.guesses_tried;
    const GridPose2D guess_GB = impl_->WorldToGrid(guesses_X_WB[i]);
    const BranchAndBoundResult2D coarse = MatchBranchAndBound2D(
        impl_->pyramid, impl_->grid.resolution_m(), search_points_B, guess_GB, options.search);
    best_leaf_score = std::max(best_leaf_score, coarse.best_leaf_score);
    if (!coarse.found) continue;
    refined_any = true;
    const GridPose2D refined_GB =
        RefineScanPose2D(impl_->grid, points_B, coarse.pose_GB, options.refine);
    const double score = InterpolatedScore2D(impl_->grid, points_B, refined_GB);
    result.score = std::max(result.score, score);
    if (score >= options.min_score) {
      result.found = true;
      result.score = score;
      result.guess_index = static_cast<int>(i);
      result.X_WB = impl_->GridToWorld(refined_GB);
      return result;
    }
  }
  std::ostringstream reason;
  reason << "no guess of " << guesses_X_WB.size() << " reached min_score " << options.min_score;
  if (refined_any) {
    reason << " (best refined score " << result.score << ")";
  } else {
    result.score = best_leaf_score;
    reason << " (no candidate passed the branch-and-bound bar " << options.search.prune_score
           << "; best cell-exact score " << best_leaf_score << ")";
  }
  result.reason = reason.str();
  return result;
}

const GridMap& GridLocalizer2D::map() const { return impl_->map; }
const GridLocalizerOptions2D& GridLocalizer2D::options() const { return impl_->options; }

}  // namespace vireloc::sim
