// Issue 17: the LiDAR map is the SLAM's map. With drift it differs from the map built
// without, and it is built at exactly the poses the SDK was told.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "scratch_files.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/scenario/scenario_runner.hpp"
#include "sim/scenario/session/mapping_session.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::kSource;
using testing::ReadText;

const std::string kScenario = kSource + "/scenarios/fast/office_points_fast.yaml";

// The fast office scenario without per-frame jitter, so only the drift differs.
ScenarioSpec LoadWithDrift(const std::string& m_per_m) {
  auto spec = LoadScenario(kScenario, {{"mapping.slam_drift_m_per_m", m_per_m},
                                       {"mapping.slam_noise_m", "0"},
                                       {"mapping.slam_noise_deg", "0"}});
  REQUIRE(spec.ok());
  return *spec;
}

}  // namespace

TEST_CASE("with SLAM drift the saved LiDAR map differs from the map without",
          "[scenario][slam_drift]") {
  const fs::path still = FreshDir("vireloc_slam_drift_", "drift_0");
  const fs::path drifting = FreshDir("vireloc_slam_drift_", "drift_0_02");
  const ScenarioSpec spec_still = LoadWithDrift("0");
  const ScenarioSpec spec_drifting = LoadWithDrift("0.02");
  CHECK(spec_drifting.mapping.slam_drift.drift_m_per_m == 0.02);
  REQUIRE(RunScenario(spec_still, {still.string(), "", nullptr, Deadline{}}).ok());
  REQUIRE(RunScenario(spec_drifting, {drifting.string(), "", nullptr, Deadline{}}).ok());
  const std::string map_still = ReadText(still / "lidar_map.pgm");
  const std::string map_drifting = ReadText(drifting / "lidar_map.pgm");
  REQUIRE_FALSE(map_still.empty());
  REQUIRE_FALSE(map_drifting.empty());
  CHECK(map_still != map_drifting);
  // Without drift and jitter a second run gives the same map: the difference is the drift's.
  const fs::path again = FreshDir("vireloc_slam_drift_", "drift_0_again");
  REQUIRE(RunScenario(spec_still, {again.string(), "", nullptr, Deadline{}}).ok());
  CHECK(ReadText(again / "lidar_map.pgm") == map_still);
}

TEST_CASE("the LiDAR map is built at the poses the SDK was told", "[scenario][slam_drift]") {
  const ScenarioSpec spec = LoadWithDrift("0.02");
  auto world = World::Load(spec.scene_file);
  REQUIRE(world.ok());
  auto rig_config = LoadRigConfig(spec.rig_file);
  REQUIRE(rig_config.ok());
  auto rig = SensorRig::Create(*rig_config, world->geometry());
  REQUIRE(rig.ok());
  auto vocabulary = LoadDefaultVocabulary();
  REQUIRE(vocabulary.ok());
  auto shared = std::make_shared<const Vocabulary>(std::move(*vocabulary));
  auto mapping = RunMappingSession({&spec, &*world, &*rig, shared, nullptr, Deadline{}});
  REQUIRE(mapping.ok());
  const std::vector<Pose>& told = mapping->slam_poses_X_WB;
  REQUIRE(told.size() == mapping->states.size());
  REQUIRE(mapping->lidar_scan_poses_X_MB.size() == told.size());
  double largest_drift_m = 0.0;
  for (std::size_t i = 0; i < told.size(); ++i) {
    CHECK(mapping->lidar_scan_poses_X_MB[i].matrix() == told[i].matrix());
    largest_drift_m = std::max(
        largest_drift_m, (told[i].translation() - mapping->states[i].X_WB.translation()).norm());
  }
  // The poses are the SLAM's, not the truth: 8 m at 2 cm per metre and 0.1 deg per metre.
  CHECK(largest_drift_m > 0.005);
  // Every keyframe carries the pose of the frame it came from.
  const std::shared_ptr<const VisualMap> map = mapping->mapper->visual_map();
  REQUIRE(map->keyframe_count() > 0);
  for (std::uint32_t id = 0; id < map->keyframe_count(); ++id) {
    auto keyframe = map->keyframe(id);
    REQUIRE(keyframe.ok());
    bool found = false;
    for (const Pose& X_WB : told) found = found || X_WB.isApprox(keyframe->X_WB, 1e-12);
    CHECK(found);
  }
}

}  // namespace vireloc::sim
