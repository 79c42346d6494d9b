// Kidnap spots: random, free, seeded, and inside the mapped corridor when the
// scenario limits them to it.
#include <catch2/catch.hpp>

#include "sim/scenario/session/path_geometry.hpp"
#include "sim/scenario/session/relocalization_session.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {
namespace {

World TinyBox() {
  auto world = World::Load(std::string(VIRELOC_SOURCE_DIR) + "/tests/sim/rig/data/tiny_box.yaml");
  INFO(world.message());
  REQUIRE(world.ok());
  return *world;
}

ScenarioSpec KidnapSpec(int count) {
  ScenarioSpec spec;
  spec.file = "test.yaml";
  spec.seed = 5;
  spec.relocalization.kidnap_count = count;
  spec.relocalization.kidnap_clearance_m = 0.2;
  return spec;
}

}  // namespace

TEST_CASE("kidnap spots are free, seeded, and stay near the mapping path when limited",
          "[scenario]") {
  const World world = TinyBox();
  const Polyline2d path{{-2.0, 0.0}, {2.0, 0.0}};
  ScenarioSpec spec = KidnapSpec(40);
  auto anywhere = AttemptPoses(spec, world, path);
  REQUIRE(anywhere.ok());
  REQUIRE(anywhere->size() == 40u);
  double farthest_m = 0.0;
  for (const Pose& X_WB : *anywhere) {
    const Eigen::Vector2d p = X_WB.translation().head<2>();
    CHECK(world.IsFree(p.x(), p.y(), 0.2));
    farthest_m = std::max(farthest_m, DistanceToPath(path, p));
  }
  CHECK(farthest_m > 1.0);  // the whole 6 x 4 m room

  spec.relocalization.kidnap_max_path_distance_m = 0.5;
  auto near = AttemptPoses(spec, world, path);
  REQUIRE(near.ok());
  REQUIRE(near->size() == 40u);
  for (const Pose& X_WB : *near) CHECK(DistanceToPath(path, X_WB.translation().head<2>()) <= 0.5);
  auto again = AttemptPoses(spec, world, path);
  REQUIRE(again.ok());
  REQUIRE(again->size() == near->size());
  for (std::size_t i = 0; i < near->size(); ++i) CHECK((*again)[i].isApprox((*near)[i]));

  // A corridor with no free spot in it is an error naming the key, not a hang.
  spec.relocalization.kidnap_max_path_distance_m = 0.1;
  auto none = AttemptPoses(spec, world, {{2.9, 1.9}, {2.9, 1.95}});
  REQUIRE_FALSE(none.ok());
  CHECK_THAT(none.message(), Catch::Contains("max_path_distance_m"));
}

}  // namespace vireloc::sim
