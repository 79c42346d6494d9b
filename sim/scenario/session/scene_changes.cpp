#include "sim/scenario/session/scene_changes.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "sim/rig/sensor_seeds.hpp"

namespace vireloc::sim {
namespace {

constexpr std::uint64_t kSceneChangeStream = 0x5343'4E45ULL;  // "SCNE"

}  // namespace

Result<ChangedScene> ApplySceneChanges(const World& world, const std::vector<SceneChange>& changes,
                                       std::uint64_t seed, const std::string& scenario_file,
                                       const std::string& key_path) {
  ChangedScene changed;
  changed.geometry = world.geometry();
  std::set<std::uint32_t> removed;
  std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> moves;
  for (std::size_t c = 0; c < changes.size(); ++c) {
    const SceneChange& change = changes[c];
    std::vector<std::uint32_t> ids;
    for (const SceneObject& object : world.objects()) {
      if (object.label == change.label) ids.push_back(object.instance_id);
    }
    if (ids.empty()) {
      return Status::Error(scenario_file + ": " + key_path + "[" + std::to_string(c) +
                           "].label = " + change.label + ": no object of the scene has this label");
    }
    // A seeded partial shuffle picks which share of them changes.
    SeededRandom random(DeriveSeed(seed, c, kSceneChangeStream));
    for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
      const std::size_t j = i + static_cast<std::size_t>(random.Uniform() * (ids.size() - i));
      std::swap(ids[i], ids[std::min(j, ids.size() - 1)]);
    }
    const std::size_t count = std::max<std::size_t>(1, std::lround(change.fraction * ids.size()));
    for (std::size_t i = 0; i < count && i < ids.size(); ++i) {
      if (change.action == SceneChange::Action::kRemove) {
        removed.insert(ids[i]);
        changed.removed_ids.push_back(ids[i]);
      } else {
        moves.emplace_back(ids[i], change.move_m);
        changed.moved_ids.push_back(ids[i]);
        changed.moves_m.push_back(change.move_m);
      }
    }
  }
  auto& meshes = changed.geometry.meshes;
  meshes.erase(
      std::remove_if(meshes.begin(), meshes.end(),
                     [&](const render::Mesh& mesh) { return removed.count(mesh.instance_id) > 0; }),
      meshes.end());
  for (render::Mesh& mesh : meshes) {
    for (const auto& [id, move_m] : moves) {
      if (mesh.instance_id != id) continue;
      for (Eigen::Vector3f& p_W : mesh.positions_W)
        p_W += Eigen::Vector3f(move_m.x(), move_m.y(), 0.0f);
    }
  }
  return changed;
}

}  // namespace vireloc::sim
