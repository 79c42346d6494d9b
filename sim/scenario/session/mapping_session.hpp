// The mapping session of a scenario: the robot's LiDAR map (the navigation grid W),
// the mapping path (waypoints or a mapping planner on that grid), the drive along
// it, and per frame one vireloc::Mapper::AddFrame with the primary SLAM's (noisy) pose,
// every camera's image and the simulated detector's boxes. The SDK never sees ground
// truth; the ground-truth states are kept for the evaluation and the report only.
//
// The LiDAR map stands for the map the robot's own LiDAR SLAM builds: 2D scans from a
// lattice of free spots (every `kSurveySpacingM`) plus every mapping frame, rasterised
// at the SLAM's estimates, never at ground truth. The mapping frames' estimates drift
// along the path (slam_drift.hpp) and jitter per frame; the survey scans are placed
// through the SLAM's error near the path (slam_map_frame.hpp) with the same jitter. So
// the map frame M is the SLAM's own, a slightly warped copy of the world W, and the
// SDK is told exactly the poses the LiDAR map was built from. The planner, which runs
// before the drive, plans on the survey at its true poses (its floor plan).
// With `primary_localizer.type: 3d` the LiDAR map is instead a point cloud: the 3D
// LiDAR's scans of every mapping frame at the SLAM's estimates, one centroid per
// `map_voxel_size_m` voxel (no survey, so the path must be waypoints).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/common/deadline.hpp"
#include "sim/rig/differential_drive.hpp"
#include "sim/rig/sensor_rig.hpp"
#include "sim/rig/slam_map_frame.hpp"
#include "sim/scenario/evaluation/object_reconstruction_eval.hpp"
#include "sim/scenario/session/path_geometry.hpp"
#include "sim/scenario/session/session_recorder.hpp"
#include "sim/scenario/spec/scenario_spec.hpp"
#include "sim/world/world.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/mapper.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc::sim {

// (stage, done, total): called after each unit of work, from the calling thread.
using ProgressCallback = std::function<void(const std::string& stage, int done, int total)>;

struct MappingOutput {
  GridMap grid;                          // the LiDAR map (ROS map_server values); 2d only
  std::vector<Eigen::Vector3d> cloud_W;  // the 3D LiDAR map (voxel centroids); 3d only
  Polyline2d path_W;                     // the mapping path as driven (waypoints)
  int spins = 0;                         // turns in place driven along it (planner spins)
  std::vector<RobotState> states;        // ground truth per frame: evaluation/report only
  // What the SDK was told, per frame: the SLAM's estimate in its map frame M (drift
  // and jitter). The name keeps the SDK's convention, where the map frame is "W".
  std::vector<Pose> slam_poses_X_WB;
  std::vector<Pose> lidar_scan_poses_X_MB;  // where each mapping scan entered the LiDAR map
  SlamDriftTrajectory slam_drift;           // the SLAM's drift per frame (no jitter)
  SlamMapFrame map_frame;                   // true pose -> map frame, for the evaluation
  std::optional<Mapper> mapper;          // the map as built; Save writes it
  ObjectMap object_map;                  // what mapper->Save writes
  MapperSummary summary;
  // Per instance id, the camera frames in which the simulated detector found it and
  // where from (detector ground truth: evaluation only).
  std::map<std::uint32_t, ObjectSightings> sightings;
  std::vector<std::string> notes;
  double survey_ms = 0, planning_ms = 0, capture_ms = 0, points_ms = 0, objects_ms = 0, grid_ms = 0;
};

struct MappingContext {
  const ScenarioSpec* spec = nullptr;
  const World* world = nullptr;
  SensorRig* rig = nullptr;  // the mapping-time scene
  std::shared_ptr<const Vocabulary> vocabulary;
  ProgressCallback progress;
  Deadline deadline;  // checked before every frame
  SessionRecorder* recorder = nullptr;  // optional: gets every mapping frame (Begin done)
};

// Lattice spacing of the LiDAR survey scans.
constexpr double kSurveySpacingM = 3.0;
// Clearance of survey and kidnap spots from obstacles.
constexpr double kRobotRadiusM = 0.3;

// Builds the LiDAR map, plans or takes the path, drives it and maps. Errors: a path
// the planner cannot produce, a waypoint off the map, a renderer failure.
Result<MappingOutput> RunMappingSession(const MappingContext& context);

// The 2D LiDAR of the rig: index of the first planar LiDAR, or nullopt.
std::optional<int> PlanarLidarIndex(const RigConfig& rig);
// The 3D LiDAR of the rig: index of the first multi-beam LiDAR, or nullopt.
std::optional<int> MultiBeamLidarIndex(const RigConfig& rig);
// The LiDAR the primary localizer of `kind` uses.
std::optional<int> PrimaryLidarIndex(LocalizerKind kind, const RigConfig& rig);

}  // namespace vireloc::sim
