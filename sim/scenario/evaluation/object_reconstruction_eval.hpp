// Evaluation of the object map a mapping session built, against the scene's ground
// truth (issue 4's office acceptance): of the objects the detector found in at least
// `min_detected_frames` mapping frames, how many have a reconstructed ellipsoid of
// the same label whose centre lies within `max_center_error_m` of the true centre.
// Each object's span of viewing directions is given with it: how the path let the
// mapper see it, next to how well it was reconstructed.
// Ground truth is read here, on the evaluation side, never by the SDK.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/rig/slam_map_frame.hpp"
#include "sim/world/world.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc::sim {

struct ObjectReconstructionOptions {
  int min_detected_frames = 15;
  double max_center_error_m = 0.15;
  // A map object farther than this from every true object of its label is a ghost.
  double ghost_distance_m = 0.5;
};

// What the mapping session's detector saw of one true object (evaluation only).
struct ObjectSightings {
  int frames = 0;  // camera frames in which the detector reported it
  // Per such frame, the direction from the object's true centre to the camera in W's
  // horizontal plane (atan2 of the offset's y and x).
  std::vector<double> bearings_rad;
};

// The horizontal span of viewing directions, in degrees: 360 minus the largest gap
// between bearings around the circle; 0 for fewer than two.
double ViewSpanDeg(std::vector<double> bearings_rad);

// One ground-truth object that qualified (detected often enough).
struct ObjectReconstructionEntry {
  std::uint32_t instance_id = 0;
  std::string label;
  int detected_frames = 0;
  double view_span_deg = 0.0;  // ViewSpanDeg of its sightings
  int map_object_id = -1;      // the map object matched to it, -1 none
  double center_error_m = -1;  // to that map object; -1 when unmatched
  bool within = false;         // matched within max_center_error_m
  Eigen::Vector3d center_error_W_m =
      Eigen::Vector3d::Constant(std::nan(""));  // map minus true centre
};

struct ObjectReconstructionStats {
  int eligible = 0;  // true objects detected in >= min_detected_frames frames
  int within = 0;    // ... of them matched within max_center_error_m
  int map_objects = 0;
  int ghosts = 0;  // map objects near no true object of their label
  double within_share() const {
    return eligible > 0 ? static_cast<double>(within) / eligible : 0.0;
  }
  std::vector<ObjectReconstructionEntry> entries;  // by instance id
};

// `sightings`: per instance id, what the simulated detector saw of the object while
// mapping. True centres are compared in the SLAM's map frame (`map_frame`; the
// default is the identity, for a map built without drift). Matching is one-to-one, nearest pairs
// first, so one ellipsoid between two desks cannot count for both.
ObjectReconstructionStats EvaluateObjectReconstruction(
    const World& world, const std::map<std::uint32_t, ObjectSightings>& sightings,
    const ObjectMap& map, const ObjectReconstructionOptions& options = {},
    const SlamMapFrame& map_frame = SlamMapFrame());

// How many of `instance_ids` the map holds: true objects matched to a map object by
// EvaluateObjectReconstruction (so only objects mapped often enough to qualify count).
int CountMappedObjects(const ObjectReconstructionStats& stats,
                       const std::vector<std::uint32_t>& instance_ids);

}  // namespace vireloc::sim
