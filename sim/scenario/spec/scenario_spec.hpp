// The contents of a scenario file (scenarios/*.yaml) as plain structs: what to map,
// how to kidnap the robot, what to measure and which thresholds must hold.
// Filled by LoadScenario (scenario_loader.hpp); the runner reads it. Nothing here touches
// YAML or the SDK; lighting uses the world's LightingSpec. The schema itself is documented in docs/scenarios.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/localizer/ndt_localizer_3d.hpp"
#include "sim/world/lighting_presets.hpp"  // LightingSpec: preset + overrides

namespace vireloc::sim {

// Which add-on pipelines produce guesses.
enum class FeatureMode { kPoints, kObjects, kBoth };

enum class LocalizerKind { k2D, k3D };

// Options of the primary LiDAR localizer stand-in (sim/localizer).
struct PrimaryLocalizerSpec {
  LocalizerKind kind = LocalizerKind::k2D;
  double search_window_m = 5.0;      // half-size of the linear search window around a guess
  double search_window_deg = 30.0;   // half-size of the angular search window
  double min_score = 0.55;           // acceptance threshold of the match score, in [0, 1]
  double grid_resolution_m = 0.05;   // occupancy grid cell size (2d)
  // 3d only: the NDT stand-in's own options (their defaults live there; the scenario
  // file sets some of them, docs/scenarios.md), plus how the map is built.
  struct Ndt : NdtLocalizerOptions3D {
    double map_voxel_size_m = 0.25;    // the saved point-cloud map: one centroid per voxel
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
  double spacing_m = 1.5;   // coverage: distance between boustrophedon lanes
  double inflation_m = 0.35;     // obstacle inflation for planning
};

struct MappingSpec {
  PathSpec path;
  double speed_mps = 0.5;
  double frame_rate_hz = 2.0;
  LightingSpec lighting;
  double slam_noise_m = 0.02;     // std-dev of the primary SLAM's position error per axis
  double slam_noise_deg = 0.3;    // std-dev of its heading error
};

// One change to the scene between mapping and relocalization (moved or removed objects).
struct SceneChange {
  std::string label;              // every object with this semantic label ...
  double fraction = 1.0;          // ... or this share of them (chosen with the seed)
  enum class Action { kRemove, kMove } action = Action::kRemove;
  Eigen::Vector2d move_m{0.0, 0.0};  // kMove: displacement in W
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
  int attempts = 20;                // offset mode: attempts spaced evenly along the path
  LightingSpec lighting;
  std::vector<SceneChange> scene_changes;
};

// The simulated detector's degradation (sim/rig/simulated_detector.hpp adds occlusion,
// distance and image-quality effects on top).
struct DetectorNoiseSpec {
  double box_noise_px = 1.5;         // std-dev of each box edge at good image quality
  double miss_rate = 0.03;           // misses of a clear, close, unoccluded object
  double false_positive_rate = 0.05; // expected spurious boxes per frame
  double min_visible_px = 120.0;     // objects with fewer visible pixels are never found
  // Misses grow with depth beyond miss_start_distance_m by miss_per_m per metre: the
  // defaults suit a room; outdoors (cars at 20-40 m) a detector reaches farther.
  double miss_start_distance_m = 6.0;
  double miss_per_m = 0.08;
};

// One regression threshold: `metric comparator limit`, metric a name from
// kThresholdMetrics (scenario_metrics.hpp).
struct ThresholdSpec {
  std::string metric;
  std::string comparator;  // one of < <= > >=
  double limit = 0.0;
};

struct ScenarioSpec {
  std::string file;            // the scenario file as given (for messages)
  std::string name;            // `name:` or the file's stem
  std::string scene_file;      // resolved against the scenario file's folder
  std::string rig_file;        // idem
  std::uint64_t seed = 1;
  FeatureMode features = FeatureMode::kPoints;
  int top_k = 5;               // guesses handed to the primary localizer
  // `both`: object guesses with an IoU score (mean 1 - IoU) at most this go first
  // (the Relocalizer's merge rule, vireloc/relocalizer.hpp).
  double object_trust_score = 0.5;
  // Object mapping fits upright ellipsoids (yaw only): the simulated robots are ground
  // robots among standing furniture and cars (ObjectMapperOptions::upright_objects).
  bool upright_objects = true;
  // Upright objects get a prior to stand along the walls (ObjectMapperOptions::
  // wall_yaw_rad), the walls' direction taken from the robot's 2D survey grid when it
  // has one (DominantWallDirection, strength >= kMinWallStrength in mapping_session).
  bool align_objects_to_walls = true;
  // Upright objects stand on the floor (ObjectMapperOptions::objects_on_floor): true
  // for the shipped scenes, whose detectable objects are furniture, plants and cars.
  bool objects_on_floor = true;
  // The robot's base stands upright on the floor (ObjectRelocalizerOptions::
  // planar_base): the shipped scenes have flat floors and the robots drive on them.
  bool planar_base = true;
  PrimaryLocalizerSpec primary_localizer;
  MappingSpec mapping;
  RelocalizationSpec relocalization;
  DetectorNoiseSpec detector;
  std::vector<ThresholdSpec> thresholds;
};

const char* ToString(FeatureMode mode);
const char* ToString(LocalizerKind kind);
const char* ToString(PathSpec::Source source);

}  // namespace vireloc::sim
