// The contents of a scenario file (scenarios/*.yaml) as plain structs: what to map,
// how to kidnap the robot, what to measure and which thresholds must hold.
// Filled by LoadScenario (scenario_loader.hpp); the runner reads it. Nothing here touches
// YAML; the SDK's parts are the SDK's own options structs; lighting uses the world's LightingSpec.
// The schema itself is documented in docs/scenarios.md.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/localizer/grid_localizer_2d.hpp"
#include "sim/localizer/ndt_localizer_3d.hpp"
#include "sim/rig/simulated_detector.hpp"
#include "sim/rig/slam_drift.hpp"
#include "sim/world/lighting_presets.hpp"  // LightingSpec: preset + overrides
#include "vireloc/mapper.hpp"
#include "vireloc/relocalizer.hpp"

namespace vireloc::sim {

// Which add-on pipelines produce guesses.
enum class FeatureMode { kPoints, kObjects, kBoth };

enum class LocalizerKind { k2D, k3D };

// Options of the primary LiDAR localizer stand-in (sim/localizer): its own options
// structs, read by its own readers (localizer_options_yaml.hpp), plus how its map is
// built.
struct PrimaryLocalizerSpec {
  LocalizerKind kind = LocalizerKind::k2D;
  GridLocalizerOptions2D grid;      // 2d: search window, min_score, ...
  double grid_resolution_m = 0.05;  // 2d: occupancy grid cell size
  struct Ndt : NdtLocalizerOptions3D {
    double map_voxel_size_m = 0.25;  // 3d: the saved point-cloud map, one centroid per voxel
  } ndt;
};

// The mapping path: either explicit waypoints or a mapping planner's output.
struct PathSpec {
  enum class Source { kWaypoints, kCoverage, kLane, kKeypoints };
  Source source = Source::kWaypoints;
  std::vector<Eigen::Vector2d> waypoints_W;  // kWaypoints: the path itself, metres in W
  // Planner inputs (metres in W). kLane: start and goal. kKeypoints: keypoints_file
  // (a JSON file, relative to the scenario file). kCoverage: the whole free space.
  std::optional<Eigen::Vector2d> start_W;
  std::optional<Eigen::Vector2d> goal_W;
  std::string keypoints_file;
  double spacing_m = 1.5;     // coverage: distance between boustrophedon lanes
  double inflation_m = 0.35;  // obstacle inflation for planning
  // Planners: a turn in place (a full circle) after every this many metres, driven and
  // captured like the rest of the path; 0: none.
  double spin_every_m = 0.0;
};

struct MappingSpec {
  PathSpec path;
  double speed_mps = 0.5;
  double frame_rate_hz = 2.0;
  LightingSpec lighting;
  // The SLAM's per-frame registration noise against its own submap, on top of its
  // drift: below a 5 cm grid cell, since every scan is inserted where it matches the
  // map (a larger white error would blur the grid as no real SLAM map is blurred).
  double slam_noise_m = 0.01;   // std-dev per axis
  double slam_noise_deg = 0.1;  // std-dev of the heading
  SlamDriftOptions slam_drift;  // its drift along the path, with loop closures
};

// One change to the scene between mapping and relocalization (moved or removed objects).
struct SceneChange {
  std::string label;      // every object with this semantic label ...
  double fraction = 1.0;  // ... or this share of them (chosen with the seed)
  enum class Action { kRemove, kMove } action = Action::kRemove;
  Eigen::Vector2d move_m{0.0, 0.0};  // kMove: displacement in W
};

// A later mapping session (`sessions:`): the robot, localized in the LiDAR map of the
// first session, drives the first session's path again under its own lighting and
// scene, and the SDK's Mapper keeps the saved visual map current (Mapper::Open).
// Scene changes are relative to the scene file, like relocalization's: each session
// states the scene as it stands then.
struct LaterSessionSpec {
  std::string name;                      // `name:` or "session N" (N from 2)
  std::optional<LightingSpec> lighting;  // unset: the first session's
  std::vector<SceneChange> scene_changes;
};

struct RelocalizationSpec {
  // Exactly one of offset_m (a path parallel to the mapping path at this lateral
  // distance, left positive) and kidnap_count (random free spots) is set.
  std::optional<double> offset_m;
  double heading_offset_deg = 0.0;  // offset mode: each attempt's heading turned by this much
  std::optional<int> kidnap_count;
  double kidnap_clearance_m = 0.4;  // kidnap spots are at least this far from obstacles
  // ... and, when set, at most this far from the mapping path: the robot is moved
  // within the area it works in (and was mapped), not anywhere in the scene.
  std::optional<double> kidnap_max_path_distance_m;
  int attempts = 20;  // offset mode: attempts spaced evenly along the path
  // Multi-view relocalization: the robot turns in place turn_deg (left) between views,
  // the last view at the attempt's pose; one view is the paper's setting.
  int view_count = 1;
  double view_turn_deg = 90.0;
  LightingSpec lighting;
  std::vector<SceneChange> scene_changes;
};

// One regression threshold: `metric comparator limit`, metric a name from
// kThresholdMetrics (scenario_metrics.hpp).
struct ThresholdSpec {
  std::string metric;
  std::string comparator;  // one of < <= > >=
  double limit = 0.0;
  // Non-empty: the threshold is known to fail, and this says why (measured, with the
  // issue that tracks it). It still fails in the summary; it does not fail the run.
  std::string expected_failure;
};

struct ScenarioSpec {
  std::string file;        // the scenario file as given (for messages)
  std::string name;        // `name:` or the file's stem
  std::string scene_file;  // resolved against the scenario file's folder
  std::string rig_file;    // idem
  std::uint64_t seed = 1;
  // `seeds: [1, 2, 3]`: `vireloc run` runs each and pools them (as --seeds does); empty:
  // the one `seed`.
  std::vector<std::uint64_t> seeds;
  FeatureMode features = FeatureMode::kPoints;
  // The SDK's own options, as the scenario sets them (spec/scenario_loader.cpp): the
  // pipelines from `features`; top_k, object_trust_score, planar_base and the window of
  // the primary localizer for the Relocalizer; upright_objects, objects_on_floor and
  // align_objects_to_walls (the wall prior from the robot's 2D survey grid, when it has
  // one) for the Mapper. The shipped scenes are ground robots among standing furniture
  // and cars, so the object switches default to true.
  MapperOptions mapper;
  RelocalizerOptions relocalizer;
  PrimaryLocalizerSpec primary_localizer;
  MappingSpec mapping;
  std::vector<LaterSessionSpec> sessions;  // after `mapping`, in order; may be empty
  RelocalizationSpec relocalization;
  // The simulated detector (its options named as the scenario's detector: keys).
  SimulatedDetectorOptions detector;
  std::vector<ThresholdSpec> thresholds;
};

const char* ToString(FeatureMode mode);
const char* ToString(LocalizerKind kind);
const char* ToString(PathSpec::Source source);

}  // namespace vireloc::sim
