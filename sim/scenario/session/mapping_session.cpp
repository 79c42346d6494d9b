#include "sim/scenario/session/mapping_session.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "sim/common/stopwatch.hpp"
#include "sim/localizer/ndt_point_cloud_3d.hpp"
#include "sim/localizer/occupancy_grid_builder_2d.hpp"
#include "sim/rig/lidar_points_from_scan.hpp"
#include "sim/rig/primary_slam_pose.hpp"
#include "sim/scenario/session/frame_mapper.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc::sim {
namespace {

// Survey frames use frame indices far from the mapping frames' so their noise is
// independent of them.
constexpr std::uint64_t kSurveyFrameBase = 50'000'000;

std::vector<Pose> SurveyPoses(const World& world) {
  std::vector<Pose> poses;
  const Bounds2d& bounds = world.bounds();
  for (double y = bounds.min_m.y() + 0.5 * kSurveySpacingM; y < bounds.max_m.y();
       y += kSurveySpacingM) {
    for (double x = bounds.min_m.x() + 0.5 * kSurveySpacingM; x < bounds.max_m.x();
         x += kSurveySpacingM) {
      if (world.IsFree(x, y, kRobotRadiusM)) poses.push_back(PlanarPose(x, y, 0.0));
    }
  }
  if (world.IsFree(0, 0, kRobotRadiusM)) poses.push_back(PlanarPose(0, 0, 0));
  return poses;
}

// One survey scan: where the robot stood (truth) and what its LiDAR returned.
struct SurveyScan {
  Pose X_WB;
  LidarPoints points;
};

Result<std::vector<SurveyScan>> ScanSurvey(SensorRig& rig, int lidar, const World& world,
                                           std::uint64_t seed) {
  std::vector<SurveyScan> scans;
  const std::vector<Pose> poses = SurveyPoses(world);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    auto scan = rig.ScanLidar(lidar, poses[i], seed, kSurveyFrameBase + i);
    if (!scan.ok()) return scan.status();
    scans.push_back({poses[i], ToLidarPoints(scan->scan, rig.config().lidars[lidar].X_BL, 0.0)});
  }
  return scans;
}

// The mapping path as a polyline (geometry: offset paths, kidnap areas, the report) and
// as the drive: the same points plus the planner's turns in place.
struct DrivenPath {
  Polyline2d path_W;
  std::vector<Waypoint> drive;
  int spins = 0;
};

Result<DrivenPath> PlannedPath(const ScenarioSpec& spec, const GridMap& grid,
                               std::vector<std::string>* notes) {
  const PathSpec& path = spec.mapping.path;
  MappingPlannerOptions options;
  options.robot_radius_m = std::max(0.05, path.inflation_m);
  options.seed = static_cast<std::uint32_t>(spec.seed & 0xffffffffu);
  options.spin_every_m = path.spin_every_m;
  MappingPathRequest request;
  if (path.source == PathSpec::Source::kLane) {
    request.planner = MappingPlannerKind::kLane;
    request.from_W = *path.start_W;
    request.to_W = *path.goal_W;
  } else if (path.source == PathSpec::Source::kKeypoints) {
    request.planner = MappingPlannerKind::kKeyPoints;
    auto keypoints = LoadKeyPointsJson(path.keypoints_file);
    if (!keypoints.ok())
      return Status::Error(spec.file + ": mapping.path.keypoints_file: " + keypoints.message());
    request.keypoints_W = *keypoints;
  } else {
    request.planner = MappingPlannerKind::kCoverage;
    request.coverage.spacing_m = path.spacing_m;
    if (path.start_W) request.coverage.start_W = *path.start_W;
  }
  auto planned = PlanMappingPath(grid, options, request);
  if (!planned.ok()) {
    return Status::Error(spec.file + ": mapping.path (planner " + ToString(path.source) +
                         "): " + planned.message());
  }
  for (const std::string& note : planned->notes) notes->push_back("planner: " + note);
  // The planner's turns in place: its kSpin segments' poses, each a heading to turn to.
  std::vector<bool> in_spin(planned->poses.size(), false);
  DrivenPath driven;
  for (const PathSegment& segment : planned->segments) {
    if (segment.reason != SegmentReason::kSpin) continue;
    ++driven.spins;
    for (std::size_t i = segment.first_pose; i <= segment.last_pose && i < in_spin.size(); ++i)
      in_spin[i] = true;
  }
  for (std::size_t i = 0; i < planned->poses.size(); ++i) {
    const PathPose& pose = planned->poses[i];
    const bool moved = driven.path_W.empty() || (driven.path_W.back() - pose.p_W()).norm() > 1e-6;
    if (moved) driven.path_W.push_back(pose.p_W());
    if (moved || in_spin[i])
      driven.drive.push_back(
          {pose.x_m, pose.y_m, in_spin[i] ? std::optional(pose.yaw_rad) : std::nullopt});
  }
  if (driven.path_W.size() < 2)
    return Status::Error(spec.file + ": mapping.path: the planner returned fewer than 2 poses");
  return driven;
}

Status CheckWaypoints(const ScenarioSpec& spec, const World& world, const Polyline2d& path_W) {
  for (std::size_t i = 0; i < path_W.size(); ++i) {
    if (!world.IsFree(path_W[i].x(), path_W[i].y(), 0.0)) {
      return Status::Error(spec.file + ": mapping.path[" + std::to_string(i) + "] = [" +
                           std::to_string(path_W[i].x()) + ", " + std::to_string(path_W[i].y()) +
                           "]: not in the scene's free space");
    }
  }
  return Status::Ok();
}

Result<DrivenPath> MappingPath(const MappingContext& context, const GridMap& grid,
                               std::vector<std::string>* notes) {
  const ScenarioSpec& spec = *context.spec;
  if (spec.mapping.path.source == PathSpec::Source::kWaypoints) {
    const Status free = CheckWaypoints(spec, *context.world, spec.mapping.path.waypoints_W);
    if (!free.ok()) return free;
    DrivenPath driven;
    driven.path_W = spec.mapping.path.waypoints_W;
    for (const Eigen::Vector2d& p_W : driven.path_W)
      driven.drive.push_back({p_W.x(), p_W.y(), std::nullopt});
    return driven;
  }
  return PlannedPath(spec, grid, notes);
}

// The survey's grid at the given poses (one per scan, in order).
Result<GridMap> SurveyGrid(const std::vector<SurveyScan>& scans,
                           const std::function<Pose(std::size_t)>& pose_of,
                           OccupancyGridBuilder2D* builder) {
  for (std::size_t i = 0; i < scans.size(); ++i) builder->AddScan(pose_of(i), scans[i].points);
  auto grid = builder->Build();
  if (!grid.ok()) return Status::Error("LiDAR survey: " + grid.message());
  return grid;
}

Status CheckLidar(const ScenarioSpec& spec, std::optional<int> lidar) {
  if (lidar) return Status::Ok();
  if (spec.primary_localizer.kind == LocalizerKind::k3D) {
    return Status::Error(
        spec.rig_file +
        ": lidars: the 3d primary localizer needs a multi-beam (3D) LiDAR in the rig");
  }
  return Status::Error(spec.rig_file +
                       ": lidars: the 2d primary localizer needs a planar LiDAR in the rig");
}

}  // namespace

Result<MappingOutput> RunMappingSession(const MappingContext& context) {
  const ScenarioSpec& spec = *context.spec;
  SensorRig& rig = *context.rig;
  MappingOutput out;
  const bool is_3d = spec.primary_localizer.kind == LocalizerKind::k3D;
  const std::optional<int> lidar = PrimaryLidarIndex(spec.primary_localizer.kind, rig.config());
  const Status has_lidar = CheckLidar(spec, lidar);
  if (!has_lidar.ok()) return has_lidar;
  if (is_3d && spec.mapping.path.source != PathSpec::Source::kWaypoints) {
    return Status::Error(
        spec.file +
        ": mapping.path: the mapping planners plan on the 2D survey grid, which the 3d "
        "primary localizer does not build; give the path as waypoints");
  }
  OccupancyGridOptions2D grid_options;
  grid_options.resolution_m = spec.primary_localizer.grid_resolution_m;
  grid_options.max_range_m = rig.config().lidars[*lidar].model.max_range_m;
  std::optional<OccupancyGridBuilder2D> grid_builder;
  std::optional<VoxelCloudBuilder3D> cloud_builder;
  if (is_3d) {
    cloud_builder.emplace(spec.primary_localizer.ndt.map_voxel_size_m,
                          spec.primary_localizer.ndt.max_point_range_m);
  } else {
    grid_builder.emplace(grid_options);
  }

  // 1. The LiDAR survey (2d): scans from a lattice of free spots. The planner plans on
  // them at their true poses (its floor plan); the LiDAR map places them as the SLAM
  // would, through its error near the path (below).
  auto start = Clock::now();
  std::vector<SurveyScan> survey;
  GridMap planning_grid;
  if (grid_builder) {
    auto scanned = ScanSurvey(rig, *lidar, *context.world, spec.seed);
    if (!scanned.ok()) return scanned.status();
    survey = std::move(*scanned);
    OccupancyGridBuilder2D planning_builder(grid_options);
    auto grid = SurveyGrid(
        survey, [&](std::size_t i) { return survey[i].X_WB; }, &planning_builder);
    if (!grid.ok()) return grid.status();
    planning_grid = std::move(*grid);
  }
  out.survey_ms = MsSince(start);

  // 2. The mapping path.
  start = Clock::now();
  auto path = MappingPath(context, planning_grid, &out.notes);
  if (!path.ok()) return path.status();
  out.path_W = path->path_W;
  out.spins = path->spins;
  out.planning_ms = MsSince(start);

  // 3. Drive it (turns in place included); the primary SLAM's estimate drifts and jitters.
  const std::vector<Waypoint>& waypoints = path->drive;
  DifferentialDriveOptions drive;
  drive.linear_speed_mps = spec.mapping.speed_mps;
  drive.frame_rate_hz = spec.mapping.frame_rate_hz;
  auto states = FollowPath(waypoints, drive);
  if (!states.ok()) return Status::Error(spec.file + ": mapping: " + states.message());
  out.states = std::move(*states);
  PrimarySlamNoise noise;
  noise.position_sigma_m = spec.mapping.slam_noise_m;
  noise.yaw_sigma_deg = spec.mapping.slam_noise_deg;
  out.slam_drift = SimulateSlamDrift(out.states, spec.mapping.slam_drift, spec.seed);
  out.map_frame = SlamMapFrame(out.states, out.slam_drift);
  for (std::size_t i = 0; i < out.states.size(); ++i) {
    const Pose X_MB = out.slam_drift.errors[i].Apply(out.states[i].X_WB);
    out.slam_poses_X_WB.push_back(NoisySlamPose(
        X_MB, noise, spec.seed, static_cast<std::uint64_t>(out.states[i].frame_index)));
  }
  GridMap survey_grid;  // the survey in the SLAM's map frame: the wall prior
  if (grid_builder) {
    start = Clock::now();
    auto grid = SurveyGrid(
        survey,
        [&](std::size_t i) {
          return NoisySlamPose(out.map_frame.ToMap(survey[i].X_WB), noise, spec.seed,
                               kSurveyFrameBase + i);
        },
        &*grid_builder);
    if (!grid.ok()) return grid.status();
    survey_grid = std::move(*grid);
    out.survey_ms += MsSince(start);
  }

  // 4. Map, frame by frame, with the SDK's Mapper.
  auto mapper = Mapper::Create(spec.mapper, context.vocabulary);
  if (!mapper.ok()) return Status::Error(spec.file + ": " + mapper.message());
  out.mapper.emplace(std::move(*mapper));
  if (grid_builder) {  // the wall prior, when the Mapper's options want one
    if (Status walls = out.mapper->SetWallGrid(survey_grid); !walls.ok()) return walls;
  }
  std::optional<SimulatedDetector> detector;
  if (spec.features != FeatureMode::kPoints) {
    auto created = SimulatedDetector::Create(spec.detector, *context.world);
    if (!created.ok()) return Status::Error(spec.file + ": detector: " + created.message());
    detector.emplace(std::move(*created));
  }
  const render::Lighting lighting = context.world->Lighting(spec.mapping.lighting);
  FrameMapper frame_mapper(context, &out, grid_builder ? &*grid_builder : nullptr,
                           cloud_builder ? &*cloud_builder : nullptr,
                           detector ? &*detector : nullptr, *lidar);
  for (std::size_t i = 0; i < out.states.size(); ++i) {
    const Status in_time = context.deadline.Check("mapping frame " + std::to_string(i + 1) +
                                                  " of " + std::to_string(out.states.size()));
    if (!in_time.ok()) return in_time;
    const Status mapped = frame_mapper.Map(out.states[i], out.slam_poses_X_WB[i], lighting,
                                           out.states[i].frame_index);
    if (!mapped.ok()) return mapped;
    if (context.progress)
      context.progress("mapping", static_cast<int>(i + 1), static_cast<int>(out.states.size()));
  }
  out.object_map = out.mapper->object_map();
  out.summary = out.mapper->Summary();
  for (const std::string& note : out.summary.notes) out.notes.push_back(note);

  // 5. The final LiDAR map: survey plus mapping scans (2d), or the mapping cloud (3d).
  start = Clock::now();
  if (cloud_builder) {
    out.cloud_W = cloud_builder->Points();
    out.grid_ms += MsSince(start);
    return out;
  }
  auto grid = grid_builder->Build();
  if (!grid.ok()) return Status::Error("LiDAR map: " + grid.message());
  out.grid = std::move(*grid);
  out.grid_ms += MsSince(start);
  return out;
}

std::optional<int> MultiBeamLidarIndex(const RigConfig& rig) {
  for (std::size_t i = 0; i < rig.lidars.size(); ++i) {
    if (rig.lidars[i].model.RingCount() > 1) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> PrimaryLidarIndex(LocalizerKind kind, const RigConfig& rig) {
  return kind == LocalizerKind::k3D ? MultiBeamLidarIndex(rig) : PlanarLidarIndex(rig);
}

std::optional<int> PlanarLidarIndex(const RigConfig& rig) {
  for (std::size_t i = 0; i < rig.lidars.size(); ++i) {
    if (rig.lidars[i].model.RingCount() == 1) return static_cast<int>(i);
  }
  return std::nullopt;
}

}  // namespace vireloc::sim
