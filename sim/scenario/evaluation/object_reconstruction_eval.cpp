#include "sim/scenario/evaluation/object_reconstruction_eval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

struct CandidatePair {
  double distance_m;
  std::size_t entry;
  std::size_t object;
};

}  // namespace

double ViewSpanDeg(std::vector<double> bearings_rad) {
  if (bearings_rad.size() < 2) return 0.0;
  for (double& b : bearings_rad) b = std::remainder(b, 2 * kPi);  // into [-pi, pi]
  std::sort(bearings_rad.begin(), bearings_rad.end());
  double largest_gap = bearings_rad.front() + 2 * kPi - bearings_rad.back();  // across +-pi
  for (std::size_t i = 1; i < bearings_rad.size(); ++i)
    largest_gap = std::max(largest_gap, bearings_rad[i] - bearings_rad[i - 1]);
  return (2 * kPi - largest_gap) * 180.0 / kPi;
}

ObjectReconstructionStats EvaluateObjectReconstruction(
    const World& world, const std::map<std::uint32_t, ObjectSightings>& sightings,
    const ObjectMap& map, const ObjectReconstructionOptions& options,
    const SlamMapFrame& map_frame) {
  ObjectReconstructionStats stats;
  const std::vector<SceneObject>& truth = world.objects();
  // Where each true object lies in the SLAM's map frame, which the map is built in.
  std::map<std::uint32_t, Eigen::Vector3d> center_M;
  for (const SceneObject& object : truth)
    center_M[object.instance_id] = map_frame.ToMap(object.center_W_m);
  const std::vector<MapObject>& objects = map.objects();
  stats.map_objects = static_cast<int>(objects.size());
  std::vector<const SceneObject*> eligible;
  for (const SceneObject& object : truth) {
    const auto seen = sightings.find(object.instance_id);
    if (seen == sightings.end() || seen->second.frames < options.min_detected_frames) continue;
    eligible.push_back(&object);
    ObjectReconstructionEntry entry;
    entry.instance_id = object.instance_id;
    entry.label = object.label;
    entry.detected_frames = seen->second.frames;
    entry.view_span_deg = ViewSpanDeg(seen->second.bearings_rad);
    stats.entries.push_back(entry);
  }
  stats.eligible = static_cast<int>(eligible.size());

  std::vector<CandidatePair> pairs;
  for (std::size_t e = 0; e < eligible.size(); ++e) {
    for (std::size_t o = 0; o < objects.size(); ++o) {
      if (objects[o].label != eligible[e]->label) continue;
      pairs.push_back(
          {(objects[o].ellipsoid.center_W - center_M[eligible[e]->instance_id]).norm(), e, o});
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
        objects[pair.object].ellipsoid.center_W - center_M[eligible[pair.entry]->instance_id];
    if (pair.distance_m <= options.max_center_error_m) {
      entry.within = true;
      ++stats.within;
    }
  }

  for (const MapObject& object : objects) {
    double nearest_m = std::numeric_limits<double>::infinity();
    for (const SceneObject& t : truth) {
      if (t.label == object.label)
        nearest_m =
            std::min(nearest_m, (center_M[t.instance_id] - object.ellipsoid.center_W).norm());
    }
    if (nearest_m > options.ghost_distance_m) ++stats.ghosts;
  }
  return stats;
}

int CountMappedObjects(const ObjectReconstructionStats& stats,
                       const std::vector<std::uint32_t>& instance_ids) {
  std::set<std::uint32_t> mapped;
  for (const ObjectReconstructionEntry& entry : stats.entries) {
    if (entry.map_object_id >= 0) mapped.insert(entry.instance_id);
  }
  return static_cast<int>(std::count_if(instance_ids.begin(), instance_ids.end(),
                                        [&](std::uint32_t id) { return mapped.count(id) > 0; }));
}

}  // namespace vireloc::sim
