// Evaluation of the object map a mapping session built, against the scene's ground
// truth (issue 4's office acceptance): of the objects the detector found in at least
// `min_detected_frames` mapping frames, how many have a reconstructed ellipsoid of
// the same label whose centre lies within `max_center_error_m` of the true centre.
// Ground truth is read here, on the evaluation side, never by the SDK.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/world/world.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc::sim {

struct ObjectReconstructionOptions {
  int min_detected_frames = 15;
  double max_center_error_m = 0.15;
  // A map object farther than this from every true object of its label is a ghost.
  double ghost_distance_m = 0.5;
};

// One ground-truth object that qualified (detected often enough).
struct ObjectReconstructionEntry {
  std::uint32_t instance_id = 0;
  std::string label;
  int detected_frames = 0;
  int map_object_id = -1;  // the map object matched to it, -1 none
  double center_error_m = -1;  // to that map object; -1 when unmatched
  Eigen::Vector3d center_error_W_m =
      Eigen::Vector3d::Constant(std::nan(""));  // map minus true centre
};

struct ObjectReconstructionStats {
  int eligible = 0;          // true objects detected in >= min_detected_frames frames
  int within = 0;            // ... of them matched within max_center_error_m
  int map_objects = 0;
  int ghosts = 0;            // map objects near no true object of their label
  double within_share() const { return eligible > 0 ? static_cast<double>(within) / eligible : 0.0; }
  std::vector<ObjectReconstructionEntry> entries;  // by instance id
};

// `detected_frames`: per instance id, the mapping frames (camera images) in which the
// simulated detector reported the object. Matching is one-to-one, nearest pairs first,
// so one ellipsoid between two desks cannot count for both.
ObjectReconstructionStats EvaluateObjectReconstruction(
    const World& world, const std::map<std::uint32_t, int>& detected_frames, const ObjectMap& map,
    const ObjectReconstructionOptions& options = {});

}  // namespace vireloc::sim
