// Scene changes between the mapping and the relocalization session (moved or
// removed objects, e.g. cars parked elsewhere): a modified copy of the world's
// triangle geometry. Which objects of a label change is drawn from the scenario seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderers/common/scene_geometry.hpp"
#include "sim/scenario/spec/scenario_spec.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {

struct ChangedScene {
  render::SceneGeometry geometry;
  std::vector<std::uint32_t> removed_ids, moved_ids;
  std::vector<Eigen::Vector2d> moves_m;  // per moved_ids entry: its displacement in W
};

// Errors name the scenario file and the change whose label matches no object;
// `key_path` is where the list stands ("relocalization.scene_changes").
Result<ChangedScene> ApplySceneChanges(
    const World& world, const std::vector<SceneChange>& changes, std::uint64_t seed,
    const std::string& scenario_file, const std::string& key_path = "relocalization.scene_changes");

}  // namespace vireloc::sim
