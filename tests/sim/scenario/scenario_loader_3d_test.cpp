// The `primary_localizer: {type: 3d, ...}` block: NDT options read strictly, keys of
// the other localizer type refused, and every error naming file, key and value.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "scratch_files.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

struct ScratchDir : testing::LoaderScratchDir {
  ScratchDir() : LoaderScratchDir("vireloc_scenario_loader_3d_") {}
};

const char* kPark = R"(
scene: scene.yaml
rig: rig.yaml
features: points
primary_localizer:
  type: 3d
  voxel_sizes_m: [6, 3, 1.5]
  min_inlier_ratio: 0.7
  max_correction_m: 4
  iterations_per_level: 5
  min_points_per_voxel: 8
  scan_voxel_size_m: 0.4
  max_point_range_m: 50
  map_voxel_size_m: 0.2
mapping:
  path: [[0, 0], [10, 0]]
relocalization:
  offset_m: 2.4
)";

}  // namespace

TEST_CASE("3d primary localizer options are read", "[scenario][loader][ndt]") {
  const ScratchDir dir;
  auto spec = ParseScenario(kPark, dir.file("park.yaml"));
  INFO((spec.ok() ? "" : spec.message()));
  REQUIRE(spec.ok());
  const PrimaryLocalizerSpec& localizer = spec->primary_localizer;
  CHECK(localizer.kind == LocalizerKind::k3D);
  CHECK(localizer.ndt.voxel_sizes_m == std::vector<double>{6.0, 3.0, 1.5});
  CHECK(localizer.ndt.min_inlier_ratio == 0.7);
  CHECK(localizer.ndt.max_correction_m == 4.0);
  CHECK(localizer.ndt.iterations_per_level == 5);
  CHECK(localizer.ndt.min_points_per_voxel == 8);
  CHECK(localizer.ndt.scan_voxel_size_m == 0.4);
  CHECK(localizer.ndt.max_point_range_m == 50.0);
  CHECK(localizer.ndt.map_voxel_size_m == 0.2);
  // Absent keys keep the stand-in's defaults.
  auto defaults = ParseScenario(kPark, dir.file("park.yaml"), {{"primary_localizer", "{type: 3d}"}});
  REQUIRE(defaults.ok());
  CHECK(defaults->primary_localizer.ndt.voxel_sizes_m == std::vector<double>{4.0, 2.0, 1.0});
  CHECK(defaults->primary_localizer.ndt.min_inlier_ratio == 0.6);
}

TEST_CASE("bad 3d primary localizer options name file, key and value", "[scenario][loader][ndt]") {
  const ScratchDir dir;
  const std::string file = dir.file("park.yaml");
  struct Case {
    std::string key, value, expect;
  };
  const std::vector<Case> cases = {
      {"primary_localizer.voxel_size_m", "1", "primary_localizer.voxel_size_m = 1: unknown key"},
      {"primary_localizer.min_score", "0.5", "primary_localizer.min_score = 0.5: only for primary_localizer.type 2d"},
      {"primary_localizer.voxel_sizes_m", "[1, 2]", "primary_localizer.voxel_sizes_m[1] = 2: sizes must not grow"},
      {"primary_localizer.voxel_sizes_m", "[4, 0.1]", "primary_localizer.voxel_sizes_m[1] = 0.1: must be in [0.2, 20]"},
      {"primary_localizer.voxel_sizes_m", "[]", "primary_localizer.voxel_sizes_m = []: must be a list of 1 to 6"},
      {"primary_localizer.voxel_sizes_m", "[4, fine]", "primary_localizer.voxel_sizes_m[1] = fine: must be a number"},
      {"primary_localizer.min_inlier_ratio", "1.5", "primary_localizer.min_inlier_ratio = 1.5: must be in (0, 1]"},
      {"primary_localizer.iterations_per_level", "0", "primary_localizer.iterations_per_level = 0: must be in [1, 100]"},
      {"primary_localizer.map_voxel_size_m", "big", "primary_localizer.map_voxel_size_m = big: must be a number"},
      {"primary_localizer.type", "2.5d", "primary_localizer.type = 2.5d"},
  };
  for (const Case& c : cases) {
    INFO(c.key << " = " << c.value);
    auto spec = ParseScenario(kPark, file, {{c.key, c.value}});
    REQUIRE_FALSE(spec.ok());
    CHECK_THAT(spec.message(), Catch::Contains(file));
    CHECK_THAT(spec.message(), Catch::Contains(c.expect));
  }
  // And the other way round: NDT keys in a 2d block.
  auto two_d = ParseScenario(kPark, file, {{"primary_localizer", "{type: 2d, min_inlier_ratio: 0.5}"}});
  REQUIRE_FALSE(two_d.ok());
  CHECK_THAT(two_d.message(), Catch::Contains("primary_localizer.min_inlier_ratio = 0.5: only for primary_localizer.type 3d"));
}

}  // namespace vireloc::sim

namespace vireloc::sim {

TEST_CASE("outdoor detector reach: miss_start_distance_m and miss_per_m", "[scenario][loader]") {
  const ScratchDir dir;
  const std::string file = dir.file("park.yaml");
  auto spec = ParseScenario(kPark, file, {{"detector", "{miss_start_distance_m: 20, miss_per_m: 0.02}"}});
  REQUIRE(spec.ok());
  CHECK(spec->detector.miss_start_distance_m == 20.0);
  CHECK(spec->detector.miss_per_m == 0.02);
  auto defaults = ParseScenario(kPark, file);
  REQUIRE(defaults.ok());
  CHECK(defaults->detector.miss_start_distance_m == 6.0);
  CHECK(defaults->detector.miss_per_m == 0.08);
  auto bad = ParseScenario(kPark, file, {{"detector.miss_per_m", "-0.1"}});
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.message(), Catch::Contains("park.yaml: detector.miss_per_m = -0.1: must be >= 0"));
}

}  // namespace vireloc::sim
