// The LiDAR stand-ins' options from YAML, read by the one function beside each
// component: a scenario's `primary_localizer:` block uses the same readers. Strict: an
// unknown key, a wrong type or a value breaking a rule is an error naming the file, the
// dotted field, the value and the rule. Absent keys keep the options' defaults.
//
//   grid localizer (2D):
//     search_window_m: 5.0             search_window_deg: 30
//     min_score: 0.55                  prune_score: 0.5
//     pyramid_levels: 7                search_voxel_size_m: 0.15
//     refine_voxel_size_m: 0.05        max_point_range_m: 30
//     min_points: 20                   translation_weight: 0.1
//     rotation_weight: 0.1             translation_delta_cost_weight: 0.004
//     rotation_delta_cost_weight: 0.1  (the matcher's prior on distance from the guess)
//   NDT localizer (3D):
//     voxel_sizes_m: [4.0, 2.0, 1.0]  min_points_per_voxel: 6  iterations_per_level: 8
//     scan_voxel_size_m: 0.3     max_point_range_m: 60    min_inlier_ratio: 0.6
//     max_correction_m: 5.0      min_points: 50
//   occupancy grid:
//     resolution_m: 0.05  hit_probability: 0.7  miss_probability: 0.4
//     max_range_m: 30     margin_m: 1.0
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "sim/common/strict_yaml.hpp"
#include "sim/localizer/grid_localizer_2d.hpp"
#include "sim/localizer/ndt_localizer_3d.hpp"
#include "sim/localizer/occupancy_grid_builder_2d.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

// The keys each reader owns (a mapping that mixes them with others, a scenario's
// primary_localizer, checks its own).
extern const std::vector<std::string> kGridLocalizerKeys;
extern const std::vector<std::string> kNdtLocalizerKeys;

// Read the component's keys of `map` into `options` and check them; other keys are the
// caller's (it calls Finish). Throw YamlError naming the key.
void ReadGridLocalizerKeys(StrictYaml& map, GridLocalizerOptions2D* options);
void ReadNdtLocalizerKeys(StrictYaml& map, NdtLocalizerOptions3D* options);

// A whole mapping of one component's options (`field` names it in errors); `options`
// is untouched on error.
Status ReadGridLocalizerOptions(const YAML::Node& node, const std::string& file,
                                const std::string& field, GridLocalizerOptions2D* options);
Status ReadNdtLocalizerOptions(const YAML::Node& node, const std::string& file,
                               const std::string& field, NdtLocalizerOptions3D* options);
Status ReadOccupancyGridOptions(const YAML::Node& node, const std::string& file,
                                const std::string& field, OccupancyGridOptions2D* options);

}  // namespace vireloc::sim
