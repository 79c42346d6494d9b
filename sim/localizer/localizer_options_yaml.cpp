#include "sim/localizer/localizer_options_yaml.hpp"

#include "sim/common/strict_yaml.hpp"

namespace vireloc::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// The validators name fields "grid_localizer.x"; the user wrote "<file>: <field>.x".
Status InFile(const std::string& file, const std::string& problem) {
  return Status::Error(file + ": " + problem);
}

}  // namespace

Status ReadGridLocalizerOptions(const YAML::Node& node, const std::string& file,
                                const std::string& field, GridLocalizerOptions2D* options) {
  try {
    StrictYaml map(node, file, field);
    map.AllowOnly({"linear_search_window_m", "angular_search_window_deg", "min_score",
                   "prune_score", "pyramid_levels", "search_voxel_size_m",
                   "refine_voxel_size_m", "max_point_range_m", "min_points",
                   "translation_weight", "rotation_weight", "translation_delta_cost_weight",
                   "rotation_delta_cost_weight"});
    GridLocalizerOptions2D o = *options;
    o.search.linear_window_m = map.NumberOr("linear_search_window_m", o.search.linear_window_m);
    o.search.angular_window_rad =
        map.NumberOr("angular_search_window_deg", o.search.angular_window_rad / kDegToRad) *
        kDegToRad;
    o.min_score = map.NumberOr("min_score", o.min_score);
    o.search.prune_score = map.NumberOr("prune_score", o.search.prune_score);
    o.pyramid_levels = map.IntegerOr("pyramid_levels", o.pyramid_levels);
    o.search_voxel_size_m = map.NumberOr("search_voxel_size_m", o.search_voxel_size_m);
    o.refine_voxel_size_m = map.NumberOr("refine_voxel_size_m", o.refine_voxel_size_m);
    o.max_point_range_m = map.NumberOr("max_point_range_m", o.max_point_range_m);
    o.min_points = map.IntegerOr("min_points", o.min_points);
    o.refine.translation_weight = map.NumberOr("translation_weight", o.refine.translation_weight);
    o.refine.rotation_weight = map.NumberOr("rotation_weight", o.refine.rotation_weight);
    o.search.translation_delta_cost_weight =
        map.NumberOr("translation_delta_cost_weight", o.search.translation_delta_cost_weight);
    o.search.rotation_delta_cost_weight =
        map.NumberOr("rotation_delta_cost_weight", o.search.rotation_delta_cost_weight);
    map.Finish();
    if (std::string problem = ValidateGridLocalizerOptions(o); !problem.empty()) {
      return InFile(file, field + " (as " + problem + ")");
    }
    if (!(o.refine.translation_weight >= 0.0) || !(o.refine.rotation_weight >= 0.0)) {
      return InFile(file, field + ".translation_weight / rotation_weight: must be >= 0");
    }
    *options = o;
    return Status::Ok();
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  }
}

Status ReadNdtLocalizerOptions(const YAML::Node& node, const std::string& file,
                               const std::string& field, NdtLocalizerOptions3D* options) {
  try {
    StrictYaml map(node, file, field);
    map.AllowOnly({"voxel_sizes_m", "min_points_per_voxel", "iterations_per_level",
                   "scan_voxel_size_m", "max_point_range_m", "min_inlier_ratio",
                   "max_correction_m", "min_points"});
    NdtLocalizerOptions3D o = *options;
    if (map.Has("voxel_sizes_m")) o.voxel_sizes_m = map.Numbers("voxel_sizes_m", -1);
    o.min_points_per_voxel = map.IntegerOr("min_points_per_voxel", o.min_points_per_voxel);
    o.iterations_per_level = map.IntegerOr("iterations_per_level", o.iterations_per_level);
    o.scan_voxel_size_m = map.NumberOr("scan_voxel_size_m", o.scan_voxel_size_m);
    o.max_point_range_m = map.NumberOr("max_point_range_m", o.max_point_range_m);
    o.min_inlier_ratio = map.NumberOr("min_inlier_ratio", o.min_inlier_ratio);
    o.max_correction_m = map.NumberOr("max_correction_m", o.max_correction_m);
    o.min_points = map.IntegerOr("min_points", o.min_points);
    if (o.voxel_sizes_m.empty()) map.Fail("voxel_sizes_m", "needs at least one size");
    for (double size_m : o.voxel_sizes_m) {
      if (!(size_m >= 0.05 && size_m <= 100.0)) map.Fail("voxel_sizes_m", "each must be in [0.05, 100]");
    }
    if (o.min_points_per_voxel < 4) map.Fail("min_points_per_voxel", "must be >= 4");
    if (o.iterations_per_level < 1) map.Fail("iterations_per_level", "must be >= 1");
    if (!(o.scan_voxel_size_m > 0.0)) map.Fail("scan_voxel_size_m", "must be > 0");
    if (!(o.max_point_range_m > 0.0)) map.Fail("max_point_range_m", "must be > 0");
    if (!(o.min_inlier_ratio > 0.0 && o.min_inlier_ratio <= 1.0)) {
      map.Fail("min_inlier_ratio", "must be in (0, 1]");
    }
    if (!(o.max_correction_m >= 0.0)) map.Fail("max_correction_m", "must be >= 0");
    if (o.min_points < 1) map.Fail("min_points", "must be >= 1");
    map.Finish();
    *options = o;
    return Status::Ok();
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  }
}

Status ReadOccupancyGridOptions(const YAML::Node& node, const std::string& file,
                                const std::string& field, OccupancyGridOptions2D* options) {
  try {
    StrictYaml map(node, file, field);
    map.AllowOnly({"resolution_m", "hit_probability", "miss_probability", "max_range_m",
                   "margin_m"});
    OccupancyGridOptions2D o = *options;
    o.resolution_m = map.NumberOr("resolution_m", o.resolution_m);
    o.hit_probability = map.NumberOr("hit_probability", o.hit_probability);
    o.miss_probability = map.NumberOr("miss_probability", o.miss_probability);
    o.max_range_m = map.NumberOr("max_range_m", o.max_range_m);
    o.margin_m = map.NumberOr("margin_m", o.margin_m);
    map.Finish();
    if (std::string problem = ValidateOccupancyGridOptions(o); !problem.empty()) {
      return InFile(file, field + " (as " + problem + ")");
    }
    *options = o;
    return Status::Ok();
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  }
}

}  // namespace vireloc::sim
