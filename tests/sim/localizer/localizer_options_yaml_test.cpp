// Strict YAML for the 2D localizer and grid options: values land in the right
// fields (degrees converted), unknown keys and broken rules name file and field.
#include <catch2/catch.hpp>

#include "sim/localizer/localizer_options_yaml.hpp"

namespace vireloc::sim {

TEST_CASE("localizer options read from YAML", "[localizer_options_yaml]") {
  GridLocalizerOptions2D options;
  const YAML::Node node = YAML::Load(
      "{search_window_m: 3.5, search_window_deg: 45, min_score: 0.6, "
      "pyramid_levels: 6}");
  const Status status = ReadGridLocalizerOptions(node, "s.yaml", "primary_localizer", &options);
  INFO(status.message());
  REQUIRE(status.ok());
  CHECK(options.search.linear_window_m == 3.5);
  CHECK(options.search.angular_window_rad == Approx(45.0 * 3.14159265358979 / 180.0));
  CHECK(options.min_score == 0.6);
  CHECK(options.pyramid_levels == 6);
  CHECK(options.search.prune_score == GridLocalizerOptions2D{}.search.prune_score);
}

TEST_CASE("localizer options: the matcher's prior on distance from the guess",
          "[localizer_options_yaml]") {
  GridLocalizerOptions2D options;
  Status status = ReadGridLocalizerOptions(
      YAML::Load("{translation_delta_cost_weight: 0.02, rotation_delta_cost_weight: 0}"),
      "s.yaml", "primary_localizer", &options);
  INFO(status.message());
  REQUIRE(status.ok());
  CHECK(options.search.translation_delta_cost_weight == 0.02);
  CHECK(options.search.rotation_delta_cost_weight == 0.0);
  status = ReadGridLocalizerOptions(YAML::Load("{translation_delta_cost_weight: -1}"), "s.yaml",
                                    "primary_localizer", &options);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.message(),
             Catch::Contains("s.yaml") && Catch::Contains("translation_delta_cost_weight = -1"));
}

TEST_CASE("localizer options: unknown keys and bad values are errors", "[localizer_options_yaml]") {
  GridLocalizerOptions2D options;
  Status status = ReadGridLocalizerOptions(YAML::Load("{linear_window_m: 3}"), "s.yaml",
                                           "primary_localizer", &options);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.message(), Catch::Contains("s.yaml") && Catch::Contains("linear_window_m"));

  status = ReadGridLocalizerOptions(YAML::Load("{min_score: 2}"), "s.yaml", "primary_localizer",
                                    &options);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.message(), Catch::Contains("min_score = 2"));
  CHECK(options.min_score == GridLocalizerOptions2D{}.min_score);  // untouched on error

  OccupancyGridOptions2D grid;
  status = ReadOccupancyGridOptions(YAML::Load("{resolution_m: -1}"), "s.yaml", "occupancy_grid",
                                    &grid);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.message(), Catch::Contains("resolution_m = -1"));
  status = ReadOccupancyGridOptions(YAML::Load("{resolution_m: 0.1, margin_m: 2}"), "s.yaml",
                                    "occupancy_grid", &grid);
  REQUIRE(status.ok());
  CHECK(grid.resolution_m == 0.1);
  CHECK(grid.margin_m == 2.0);
}

TEST_CASE("NDT options read from YAML, strictly", "[localizer_options_yaml]") {
  NdtLocalizerOptions3D options;
  Status status = ReadNdtLocalizerOptions(
      YAML::Load("{voxel_sizes_m: [3.0, 1.5, 0.75], min_inlier_ratio: 0.7}"), "s.yaml",
      "ndt_localizer", &options);
  INFO(status.message());
  REQUIRE(status.ok());
  CHECK(options.voxel_sizes_m == std::vector<double>{3.0, 1.5, 0.75});
  CHECK(options.min_inlier_ratio == 0.7);
  status = ReadNdtLocalizerOptions(YAML::Load("{voxel_sizes_m: [0.01]}"), "s.yaml",
                                   "ndt_localizer", &options);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.message(), Catch::Contains("ndt_localizer.voxel_sizes_m"));
  status = ReadNdtLocalizerOptions(YAML::Load("{min_inliers: 3}"), "s.yaml", "ndt_localizer",
                                   &options);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.message(), Catch::Contains("min_inliers"));
}

}  // namespace vireloc::sim
