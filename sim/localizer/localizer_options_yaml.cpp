#include "sim/localizer/localizer_options_yaml.hpp"

#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

// The validators name fields "grid_localizer.x"; the user wrote "<file>: <field>.x".
Status InFile(const std::string& file, const std::string& problem) {
  return Status::Error(file + ": " + problem);
}

}  // namespace

const std::vector<std::string> kGridLocalizerKeys = {"search_window_m",
                                                     "search_window_deg",
                                                     "min_score",
                                                     "prune_score",
                                                     "pyramid_levels",
                                                     "search_voxel_size_m",
                                                     "refine_voxel_size_m",
                                                     "max_point_range_m",
                                                     "min_points",
                                                     "translation_weight",
                                                     "rotation_weight",
                                                     "translation_delta_cost_weight",
                                                     "rotation_delta_cost_weight"};
const std::vector<std::string> kNdtLocalizerKeys = {
    "voxel_sizes_m",     "min_points_per_voxel", "iterations_per_level", "scan_voxel_size_m",
    "max_point_range_m", "min_inlier_ratio",     "max_correction_m",     "min_points"};

void ReadGridLocalizerKeys(StrictYaml& map, GridLocalizerOptions2D* options) {
  GridLocalizerOptions2D& o = *options;
  o.search.linear_window_m = map.NumberOr("search_window_m", o.search.linear_window_m);
  map.Check(o.search.linear_window_m > 0.0 && o.search.linear_window_m <= 50.0, "search_window_m",
            "must be in (0, 50]");
  if (map.Has("search_window_deg")) {  // degrees in the file, radians in the options
    const double window_deg = map.Number("search_window_deg");
    map.Check(window_deg > 0.0 && window_deg <= 180.0, "search_window_deg", "must be in (0, 180]");
    o.search.angular_window_rad = DegToRad(window_deg);
  }
  o.min_score = map.NumberOr("min_score", o.min_score, 0.0, 1.0);
  o.search.prune_score = map.NumberOr("prune_score", o.search.prune_score);
  o.pyramid_levels = map.IntegerOr("pyramid_levels", o.pyramid_levels);
  o.search_voxel_size_m = map.NumberOr("search_voxel_size_m", o.search_voxel_size_m);
  o.refine_voxel_size_m = map.NumberOr("refine_voxel_size_m", o.refine_voxel_size_m);
  o.max_point_range_m = map.NumberOr("max_point_range_m", o.max_point_range_m);
  o.min_points = map.IntegerOr("min_points", o.min_points);
  o.refine.translation_weight =
      map.NumberOr("translation_weight", o.refine.translation_weight, 0.0);
  o.refine.rotation_weight = map.NumberOr("rotation_weight", o.refine.rotation_weight, 0.0);
  o.search.translation_delta_cost_weight =
      map.NumberOr("translation_delta_cost_weight", o.search.translation_delta_cost_weight);
  o.search.rotation_delta_cost_weight =
      map.NumberOr("rotation_delta_cost_weight", o.search.rotation_delta_cost_weight);
  if (std::string problem = ValidateGridLocalizerOptions(o); !problem.empty()) {
    throw YamlError(map.file() + ": " +
                    (map.path().empty() ? std::string("(top level)") : map.path()) + " (as " +
                    problem + ")");
  }
}

void ReadNdtLocalizerKeys(StrictYaml& map, NdtLocalizerOptions3D* options) {
  NdtLocalizerOptions3D& o = *options;
  if (map.Has("voxel_sizes_m")) {
    const YAML::Node list = map.Node("voxel_sizes_m");
    if (!list.IsSequence() || list.size() == 0 || list.size() > 6) {
      map.Fail("voxel_sizes_m", "must be a list of 1 to 6 sizes, coarse to fine");
    }
    o.voxel_sizes_m.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key_path = map.KeyPath("voxel_sizes_m") + "[" + std::to_string(i) + "]";
      const double size_m = ReadNumber(list[i], map.file(), key_path);
      if (!(size_m >= 0.2 && size_m <= 20.0)) {
        throw YamlError(map.file() + ": " + key_path + " = " + DescribeYaml(list[i]) +
                        ": must be in [0.2, 20]");
      }
      if (!o.voxel_sizes_m.empty() && size_m > o.voxel_sizes_m.back()) {
        throw YamlError(map.file() + ": " + key_path + " = " + DescribeYaml(list[i]) +
                        ": sizes must not grow (coarse to fine)");
      }
      o.voxel_sizes_m.push_back(size_m);
    }
  }
  o.min_inlier_ratio = map.NumberOr("min_inlier_ratio", o.min_inlier_ratio);
  map.Check(o.min_inlier_ratio > 0.0 && o.min_inlier_ratio <= 1.0, "min_inlier_ratio",
            "must be in (0, 1]");
  o.max_correction_m = map.NumberOr("max_correction_m", o.max_correction_m, 0.0, 50.0);
  o.iterations_per_level = map.IntegerOr("iterations_per_level", o.iterations_per_level, 1, 100);
  o.min_points_per_voxel = map.IntegerOr("min_points_per_voxel", o.min_points_per_voxel, 4, 1000);
  o.scan_voxel_size_m = map.NumberOr("scan_voxel_size_m", o.scan_voxel_size_m, 0.05, 5.0);
  o.max_point_range_m = map.NumberOr("max_point_range_m", o.max_point_range_m, 1.0, 500.0);
  o.min_points = map.IntegerOr("min_points", o.min_points, 1, 1000000);
}

Status ReadGridLocalizerOptions(const YAML::Node& node, const std::string& file,
                                const std::string& field, GridLocalizerOptions2D* options) {
  try {
    StrictYaml map(node, file, field);
    map.AllowOnly(kGridLocalizerKeys);
    GridLocalizerOptions2D o = *options;
    ReadGridLocalizerKeys(map, &o);
    map.Finish();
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
    map.AllowOnly(kNdtLocalizerKeys);
    NdtLocalizerOptions3D o = *options;
    ReadNdtLocalizerKeys(map, &o);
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
