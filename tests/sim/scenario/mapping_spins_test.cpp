// Issue 18: the planner's turns in place are driven and captured, not dropped.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "scratch_files.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/scenario/session/mapping_session.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::sim {
namespace {

// The fast office aisle as a lane planned from -6 to 2, spinning every `spin_every_m`.
Result<MappingOutput> MapLane(double spin_every_m) {
  auto spec = LoadScenario(testing::kSource + "/scenarios/fast/office_points_fast.yaml");
  REQUIRE(spec.ok());
  spec->mapping.path.source = PathSpec::Source::kLane;
  spec->mapping.path.start_W = Eigen::Vector2d(-6, 0);
  spec->mapping.path.goal_W = Eigen::Vector2d(2, 0);
  spec->mapping.path.spin_every_m = spin_every_m;
  auto world = World::Load(spec->scene_file);
  REQUIRE(world.ok());
  auto rig_config = LoadRigConfig(spec->rig_file);
  REQUIRE(rig_config.ok());
  auto rig = SensorRig::Create(*rig_config, world->geometry());
  REQUIRE(rig.ok());
  auto vocabulary = LoadDefaultVocabulary();
  REQUIRE(vocabulary.ok());
  auto shared = std::make_shared<const Vocabulary>(std::move(*vocabulary));
  return RunMappingSession({&*spec, &*world, &*rig, shared, nullptr, Deadline{}});
}

// Frames at which the robot stands still and turns.
int TurningInPlace(const MappingOutput& mapping) {
  int frames = 0;
  for (const RobotState& state : mapping.states)
    frames += state.linear_speed_mps == 0.0 && state.angular_speed_radps != 0.0;
  return frames;
}

}  // namespace

TEST_CASE("mapping drives and captures the planner's spins", "[scenario][spins]") {
  auto plain = MapLane(0.0);
  REQUIRE(plain.ok());
  auto spinning = MapLane(4.0);
  REQUIRE(spinning.ok());
  CHECK(plain->spins == 0);
  REQUIRE(spinning->spins >= 1);
  // A full circle at 90 deg/s is 4 s: at 1 Hz at least 3 more frames per spin.
  INFO("frames " << plain->states.size() << " vs " << spinning->states.size());
  CHECK(spinning->states.size() >= plain->states.size() + 3 * spinning->spins);
  CHECK(TurningInPlace(*spinning) >= 3 * spinning->spins);
  // The same path geometry either way: spins add frames, not places.
  CHECK(spinning->path_W.size() == plain->path_W.size());
  // And the views while turning reach the map: more keyframes than without.
  CHECK(spinning->summary.keyframes > plain->summary.keyframes);
}

TEST_CASE("spin_every_m is read and checked", "[scenario][spins]") {
  testing::LoaderScratchDir dir("vireloc_spins_loader_");
  const std::string base =
      "scene: scene.yaml\nrig: rig.yaml\nfeatures: points\n"
      "relocalization: {kidnap: {count: 2}}\nmapping:\n  path: {planner: coverage, ";
  auto spec = ParseScenario(base + "spin_every_m: 12}\n", dir.file("s.yaml"), {});
  REQUIRE(spec.ok());
  CHECK(spec->mapping.path.spin_every_m == 12.0);
  CHECK_THAT(ParseScenario(base + "spin_every_m: 0.5}\n", dir.file("s.yaml"), {}).message(),
             Catch::Contains("spin_every_m = 0.5: must be 0 (no spins) or in [1, 1000]"));
}

}  // namespace vireloc::sim
