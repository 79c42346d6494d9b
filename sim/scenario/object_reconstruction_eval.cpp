#include "sim/scenario/object_reconstruction_eval.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

namespace vireloc::sim {
namespace {

struct CandidatePair {
  double distance_m;
  std::size_t entry;
  std::size_t object;
};

}  // namespace

ObjectReconstructionStats EvaluateObjectReconstruction(const World& world,
                                                       const std::map<std::uint32_t, int>& detected_frames,
                                                       const ObjectMap& map,
                                                       const ObjectReconstructionOptions& options) {
  ObjectReconstructionStats stats;
  const std::vector<SceneObject>& truth = world.objects();
  const std::vector<MapObject>& objects = map.objects();
  stats.map_objects = static_cast<int>(objects.size());
  std::vector<const SceneObject*> eligible;
  for (const SceneObject& object : truth) {
    const auto seen = detected_frames.find(object.instance_id);
    if (seen == detected_frames.end() || seen->second < options.min_detected_frames) continue;
    eligible.push_back(&object);
    stats.entries.push_back({object.instance_id, object.label, seen->second, -1, -1});
  }
  stats.eligible = static_cast<int>(eligible.size());

  std::vector<CandidatePair> pairs;
  for (std::size_t e = 0; e < eligible.size(); ++e) {
    for (std::size_t o = 0; o < objects.size(); ++o) {
      if (objects[o].label != eligible[e]->label) continue;
      pairs.push_back({(objects[o].ellipsoid.center_W - eligible[e]->center_W_m).norm(), e, o});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const CandidatePair& a, const CandidatePair& b) {
    return std::tie(a.distance_m, a.entry, a.object) < std::tie(b.distance_m, b.entry, b.object);
  });
  std::vector<bool> object_used(objects.size(), false);
  for (const CandidatePair& pair : pairs) {
    ObjectReconstructionEntry& entry = stats.entries[pair.entry];
    if (entry.map_object_id >= 0 || object_used[pair.object]) continue;
    object_used[pair.object] = true;
    entry.map_object_id = objects[pair.object].id;
    entry.center_error_m = pair.distance_m;
    entry.center_error_W_m =
        objects[pair.object].ellipsoid.center_W - eligible[pair.entry]->center_W_m;
    if (pair.distance_m <= options.max_center_error_m) ++stats.within;
  }

  for (const MapObject& object : objects) {
    double nearest_m = std::numeric_limits<double>::infinity();
    for (const SceneObject& t : truth) {
      if (t.label == object.label) nearest_m = std::min(nearest_m, (t.center_W_m - object.ellipsoid.center_W).norm());
    }
    if (nearest_m > options.ghost_distance_m) ++stats.ghosts;
  }
  return stats;
}

}  // namespace vireloc::sim
