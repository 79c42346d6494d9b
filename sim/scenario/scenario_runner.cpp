#include "sim/scenario/scenario_runner.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "sim/common/stopwatch.hpp"
#include "sim/localizer/global_search_2d.hpp"
#include "sim/localizer/global_search_3d.hpp"
#include "sim/localizer/grid_localizer_2d.hpp"
#include "sim/localizer/ndt_localizer_3d.hpp"
#include "sim/localizer/ndt_point_cloud_3d.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/scenario/evaluation/object_reconstruction_eval.hpp"
#include "sim/scenario/evaluation/scenario_evaluation.hpp"
#include "sim/scenario/report/cloud_top_view.hpp"
#include "sim/scenario/session/later_mapping_session.hpp"
#include "sim/scenario/session/relocalization_session.hpp"
#include "sim/scenario/session/scene_changes.hpp"
#include "vireloc/grid_map.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;
void Report(const RunOptions& options, const std::string& stage) {
  if (options.progress) options.progress(stage, 0, 0);
}

Status CheckInputs(const ScenarioSpec& spec, const World& world) {
  const Status mapping = world.CheckLighting(spec.mapping.lighting);
  if (!mapping.ok()) return Status::Error(spec.file + ": mapping.lighting: " + mapping.message());
  const Status reloc = world.CheckLighting(spec.relocalization.lighting);
  if (!reloc.ok()) return Status::Error(spec.file + ": relocalization.lighting: " + reloc.message());
  return Status::Ok();
}

// The 3d stand-in from the saved cloud, as a restarted robot would load it.
Result<std::unique_ptr<PrimaryLocalizer>> MakeLocalizer3D(const ScenarioSpec& spec, const std::string& cloud_pcd) {
  auto cloud = LoadPointCloudPcd(cloud_pcd);
  if (!cloud.ok()) return cloud.status();
  auto localizer = NdtLocalizer3D::Create(*cloud, spec.primary_localizer.ndt);  // its NDT options part
  if (!localizer.ok()) return Status::Error(cloud_pcd + ": " + localizer.message());
  return std::unique_ptr<PrimaryLocalizer>(std::move(*localizer));
}

// The robot's LiDAR localizer and, kidnapped on a 2D map, the LiDAR-only robot's global
// search (the first baseline), both over the one saved map a restarted robot loads.
struct LidarLocalizers {
  std::unique_ptr<PrimaryLocalizer> primary;
  std::unique_ptr<GlobalSearch> global_search;  // kidnap runs only
};

Result<LidarLocalizers> MakeLocalizers(const ScenarioSpec& spec, const std::string& out_dir) {
  LidarLocalizers out;
  if (spec.primary_localizer.kind == LocalizerKind::k3D) {
    const std::string cloud_pcd = (fs::path(out_dir) / kPointCloudMapFile).string();
    auto localizer = MakeLocalizer3D(spec, cloud_pcd);
    if (!localizer.ok()) return localizer.status();
    out.primary = std::move(*localizer);
    if (spec.relocalization.kidnap_count) {
      auto cloud = LoadPointCloudPcd(cloud_pcd);
      if (!cloud.ok()) return cloud.status();
      auto global = GlobalSearch3D::Create(*cloud, spec.primary_localizer.ndt);
      if (!global.ok()) return Status::Error(cloud_pcd + ": " + global.message());
      out.global_search = std::move(*global);
    }
    return out;
  }
  const std::string grid_yaml = (fs::path(out_dir) / kGridMapFile).string();
  auto localizer = GridLocalizer2D::Load(grid_yaml, spec.primary_localizer.grid);
  if (!localizer.ok()) return Status::Error(grid_yaml + ": " + localizer.message());
  if (spec.relocalization.kidnap_count) {
    auto global = GlobalSearch2D::Create((*localizer)->map(), (*localizer)->options());
    if (!global.ok()) return Status::Error(grid_yaml + ": " + global.message());
    out.global_search = std::make_unique<GlobalSearch2D>(std::move(*global));
  }
  out.primary = std::move(*localizer);
  return out;
}

Status SaveMaps(const ScenarioSpec& spec, const std::string& out_dir,
                const MappingOutput& mapping) {
  // Mapper::Save and SaveGridMap write atomically (temporary file + rename).
  const Status saved = mapping.mapper->Save((fs::path(out_dir) / kVisualMapFile).string());
  if (!saved.ok()) return saved;
  // The localizer type decides, not the data: an empty 3D cloud is SavePointCloudPcd's
  // error to report, never a reason to write an empty grid instead.
  if (spec.primary_localizer.kind == LocalizerKind::k3D) {
    return SavePointCloudPcd((fs::path(out_dir) / kPointCloudMapFile).string(), mapping.cloud_W);
  }
  return SaveGridMap(mapping.grid, (fs::path(out_dir) / kGridMapFile).string());
}

ReconstructionMetrics ReconstructionSummary(const World& world, const SlamMapFrame& map_frame,
                                            const ObjectReconstructionStats& stats) {
  ReconstructionMetrics metrics;
  metrics.eligible = stats.eligible;
  metrics.within = stats.within;
  metrics.map_objects = stats.map_objects;
  metrics.ghosts = stats.ghosts;
  // No eligible object: no share (NaN, reported as null; a threshold on it fails).
  metrics.within_share = stats.eligible > 0 ? stats.within_share() : NAN;
  std::vector<double> errors;
  for (const ObjectReconstructionEntry& entry : stats.entries) {
    const double error_m = entry.center_error_m >= 0 ? entry.center_error_m : kMissing;
    errors.push_back(error_m);
    const SceneObject* object = world.FindObject(entry.instance_id);
    metrics.entries.push_back(
        {object ? object->name : std::to_string(entry.instance_id), entry.label,
         entry.detected_frames, entry.view_span_deg, entry.map_object_id, error_m, entry.within,
         entry.center_error_W_m,  // NaN when unmatched
         object ? object->size_W_m : Eigen::Vector3d::Zero(),
         object ? map_frame.ToMap(object->center_W_m) : Eigen::Vector3d::Zero()});
  }
  metrics.center_error_m_p50 = Percentile(errors, 0.5);
  return metrics;
}

void AddSlamError(const MappingOutput& mapping, MappingStats* stats) {
  std::vector<double> errors_m;
  for (std::size_t i = 0; i < mapping.states.size() && i < mapping.slam_poses_X_WB.size(); ++i) {
    const PoseError error = ComparePoses(mapping.states[i].X_WB, mapping.slam_poses_X_WB[i]);
    errors_m.push_back(error.position_m);
    stats->slam_error_m_max = std::max(stats->slam_error_m_max, error.position_m);
    stats->slam_error_deg_max = std::max(stats->slam_error_deg_max, error.angle_deg);
  }
  stats->slam_error_m_p50 = errors_m.empty() ? 0.0 : Percentile(errors_m, 0.5);
  stats->slam_loop_closures = static_cast<int>(mapping.slam_drift.loop_closures.size());
}

RunResult Evaluate(const ScenarioSpec& spec, const World& world, const MappingOutput& mapping,
                   const std::vector<AttemptOutput>& outputs, const GlobalSearch* global_search) {
  RunResult result;
  result.scenario = spec.name;
  result.seed = spec.seed;
  result.features = spec.features;
  result.kidnap = spec.relocalization.kidnap_count.has_value();
  result.baseline_seeding = result.kidnap ? kBaselineSeeding : "";
  result.baseline_global_search = global_search ? global_search->Description() : "";
  result.view_count = spec.relocalization.view_count;
  result.view_turn_deg = spec.relocalization.view_turn_deg;
  for (const AttemptOutput& output : outputs)
    result.attempts.push_back(EvaluateAttempt(output, spec.relocalizer.window));
  std::optional<ObjectReconstructionStats> reconstruction;
  if (spec.features != FeatureMode::kPoints) {
    reconstruction = EvaluateObjectReconstruction(world, mapping.sightings, mapping.object_map, {},
                                                  mapping.map_frame);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      result.attempts[i].map_objects_in_view =
          CountMappedObjects(*reconstruction, outputs[i].visible_object_ids);
    }
  }
  result.metrics = ComputeMetrics(result.attempts, spec.features);
  if (reconstruction) {
    result.metrics.object_reconstruction =
        ReconstructionSummary(world, mapping.map_frame, *reconstruction);
  }
  result.thresholds = EvaluateThresholds(result.metrics, spec.thresholds);
  result.mapping.frames = static_cast<int>(mapping.states.size());
  result.mapping.keyframes = mapping.summary.keyframes;
  result.mapping.map_points = mapping.summary.triangulated_points;
  result.mapping.objects = static_cast<int>(mapping.object_map.size());
  result.mapping.path_length_m = PathLength(mapping.path_W);
  result.mapping.spins = mapping.spins;
  AddSlamError(mapping, &result.mapping);
  result.mapping.visual_map_file = kVisualMapFile;
  const bool is_3d = spec.primary_localizer.kind == LocalizerKind::k3D;
  result.mapping.grid_map_file = is_3d ? kPointCloudMapFile : kGridMapFile;
  result.mapping_path_W = mapping.path_W;
  result.notes = mapping.notes;
  if (is_3d) {
    char voxel[32];
    std::snprintf(voxel, sizeof(voxel), "%g", spec.primary_localizer.ndt.map_voxel_size_m);
    result.notes.push_back("LiDAR map: " + std::to_string(mapping.cloud_W.size()) +
                           " points (3D LiDAR at the SLAM poses, one per " + voxel +
                           " m voxel); the top view shows its points 0.3-4 m above the floor in 0.5 m cells");
  }
  return result;
}

void AddTiming(const MappingOutput& mapping, const std::vector<AttemptOutput>& outputs, RunResult* result) {
  auto& timing = result->timing_ms;
  timing["lidar_survey"] = mapping.survey_ms;
  timing["path_planning"] = mapping.planning_ms;
  timing["mapping_capture"] = mapping.capture_ms;
  timing["mapping_points"] = mapping.points_ms;
  timing["mapping_objects"] = mapping.objects_ms;
  timing["mapping_grid"] = mapping.grid_ms;
  for (const AttemptOutput& output : outputs) {
    timing["relocalization_capture"] += output.capture_ms;
    timing["relocalization_points"] += output.points_ms;
    timing["relocalization_objects"] += output.objects_ms;
    timing["primary_localizer"] += output.localizer_ms;
  }
}

// Distinct notes of the attempts (e.g. "points (upward): too few features"), counted:
// notes that differ only in their numbers are one note, shown as first seen.
void AddAttemptNotes(const std::vector<AttemptOutput>& outputs, RunResult* result) {
  std::map<std::string, std::pair<std::string, int>> counts;
  std::vector<std::string> order;
  for (const AttemptOutput& output : outputs) {
    for (const std::string& note : output.notes) {
      std::string key;
      for (char c : note) key += std::isdigit(static_cast<unsigned char>(c)) ? '#' : c;
      auto [entry, inserted] = counts.try_emplace(key, note, 0);
      if (inserted) order.push_back(key);
      ++entry->second.second;
    }
  }
  for (const std::string& key : order) {
    result->notes.push_back(counts[key].first + " (" + std::to_string(counts[key].second) + " attempts)");
  }
}

// A copy written beside and renamed into place: never a half-written file.
Status CopyAtomically(const fs::path& from, const fs::path& to) {
  const fs::path temporary = to.string() + ".tmp";
  std::error_code error;
  fs::copy_file(from, temporary, fs::copy_options::overwrite_existing, error);
  if (!error) fs::rename(temporary, to, error);
  if (error) {
    fs::remove(temporary, error);
    return Status::Error(to.string() + ": cannot copy " + from.string() + ": " + error.message());
  }
  return Status::Ok();
}

// The nearest map object of `label` to p_M, or infinity.
double NearestOfLabel(const ObjectMap& map, const std::string& label, const Eigen::Vector3d& p_M) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const MapObject& object : map.objects()) {
    if (object.label == label)
      nearest = std::min(nearest, (object.ellipsoid.center_W - p_M).norm());
  }
  return nearest;
}

// What a later session did, judged against the scene it saw (evaluation truth).
LaterSessionStats SessionStats(const ScenarioSpec& spec, const World& world,
                               const SlamMapFrame& map_frame, const ObjectMap& before,
                               const LaterSessionOutput& session) {
  LaterSessionStats stats;
  stats.name = session.name;
  stats.frames = session.frames;
  stats.keyframes = session.summary.keyframes;
  stats.keyframes_added = session.summary.keyframes_added;
  stats.skipped_known_view = session.summary.skipped_known_view;
  stats.objects = static_cast<int>(session.object_map.size());
  stats.objects_reestimated = session.summary.objects_reestimated;
  stats.objects_retired = session.summary.objects_retired;
  stats.objects_added = session.summary.objects_added;
  const ChangedScene& scene = session.scene;
  std::vector<double> new_place_errors_m;
  for (std::size_t i = 0; i < scene.moved_ids.size(); ++i) {
    const SceneObject* object = world.FindObject(scene.moved_ids[i]);
    const auto seen = session.sightings.find(scene.moved_ids[i]);
    if (!object || seen == session.sightings.end() ||
        seen->second.frames < spec.mapper.objects.min_map_observations) {
      continue;
    }
    const Eigen::Vector3d old_W = object->center_W_m;
    const Eigen::Vector3d new_W =
        old_W + Eigen::Vector3d(scene.moves_m[i].x(), scene.moves_m[i].y(), 0);
    const double at_new = NearestOfLabel(session.object_map, object->label, map_frame.ToMap(new_W));
    ++stats.moved_objects;
    new_place_errors_m.push_back(at_new);
    stats.moved_at_new_place += at_new <= kSessionObjectRadiusM;
    stats.moved_left_at_old_place +=
        NearestOfLabel(session.object_map, object->label, map_frame.ToMap(old_W)) <=
        kSessionObjectRadiusM;
  }
  stats.moved_new_place_error_m_p50 =
      new_place_errors_m.empty() ? NAN : Percentile(new_place_errors_m, 0.5);
  for (std::uint32_t id : scene.removed_ids) {
    const SceneObject* object = world.FindObject(id);
    if (!object) continue;
    const Eigen::Vector3d old_M = map_frame.ToMap(object->center_W_m);
    if (NearestOfLabel(before, object->label, old_M) > kSessionObjectRadiusM) continue;
    ++stats.removed_objects;
    stats.removed_left_in_map +=
        NearestOfLabel(session.object_map, object->label, old_M) <= kSessionObjectRadiusM;
  }
  return stats;
}

// `sessions:`: keeps the first session's map, then runs every later session on the
// saved map in turn.
Result<std::vector<LaterSessionStats>> RunLaterSessions(
    const ScenarioSpec& spec, const World& world, const RigConfig& rig_config,
    const MappingOutput& mapping, std::shared_ptr<const Vocabulary> vocabulary,
    const RunOptions& options, RunResult* timing) {
  std::vector<LaterSessionStats> stats;
  if (spec.sessions.empty()) return stats;
  const fs::path map_path = fs::path(options.out_dir) / kVisualMapFile;
  if (Status copied = CopyAtomically(map_path, fs::path(options.out_dir) / kFirstSessionMapFile);
      !copied.ok()) {
    return copied;
  }
  ObjectMap before = mapping.object_map;
  for (std::size_t i = 0; i < spec.sessions.size(); ++i) {
    Report(options, "mapping session " + std::to_string(i + 2) + ": " + spec.sessions[i].name);
    LaterSessionContext context{&spec,
                                &world,
                                &rig_config,
                                &mapping,
                                vocabulary,
                                map_path.string(),
                                static_cast<int>(i),
                                options.progress,
                                options.deadline};
    auto session = RunLaterMappingSession(context);
    if (!session.ok()) return session.status();
    stats.push_back(SessionStats(spec, world, mapping.map_frame, before, *session));
    before = session->object_map;
    timing->timing_ms["sessions_capture"] += session->capture_ms;
    timing->timing_ms["sessions_points"] += session->points_ms;
    timing->timing_ms["sessions_objects"] += session->objects_ms;
  }
  return stats;
}

FirstSessionMapMetrics FirstSessionMetrics(const RunMetrics& m) {
  FirstSessionMapMetrics f;
  f.success_rate = m.success_rate;
  f.wrong_accept_rate = m.wrong_accept_rate;
  f.shares = m.guess_shares;
  f.points_shares = m.points_guess_shares;
  f.objects_shares = m.objects_guess_shares;
  return f;
}

}  // namespace

Result<Relocalizer> LoadRelocalizer(const ScenarioSpec& spec, const std::string& out_dir,
                                    std::shared_ptr<const Vocabulary> vocabulary) {
  return Relocalizer::Load(spec.relocalizer, (fs::path(out_dir) / kVisualMapFile).string(),
                           std::move(vocabulary));
}

Result<RunResult> RunScenario(const ScenarioSpec& spec, const RunOptions& options) {
  std::error_code error;
  fs::create_directories(options.out_dir, error);
  if (error) return Status::Error(options.out_dir + ": cannot create the output folder: " + error.message());
  Report(options, "loading world");
  auto world = World::Load(spec.scene_file);
  if (!world.ok()) return Status::Error(spec.file + ": scene: " + world.message());
  const Status inputs = CheckInputs(spec, *world);
  if (!inputs.ok()) return inputs;
  if (spec.mapping.path.source == PathSpec::Source::kWaypoints) {
    // Fail before the slow part when the offset path leaves the map.
    auto poses = AttemptPoses(spec, *world, spec.mapping.path.waypoints_W);
    if (!poses.ok()) return poses.status();
  }
  auto rig_config = LoadRigConfig(spec.rig_file);
  if (!rig_config.ok()) return Status::Error(spec.file + ": rig: " + rig_config.message());
  auto vocabulary_file =
      options.vocabulary_file.empty() ? DefaultVocabularyFile() : options.vocabulary_file;
  if (!vocabulary_file.ok()) return vocabulary_file.status();
  auto vocabulary = Vocabulary::Load(*vocabulary_file);
  if (!vocabulary.ok()) return Status::Error(*vocabulary_file + ": " + vocabulary.message());
  auto shared_vocabulary = std::make_shared<const Vocabulary>(std::move(*vocabulary));
  auto rig = SensorRig::Create(*rig_config, world->geometry());
  if (!rig.ok()) return Status::Error(spec.rig_file + ": " + rig.message());

  if (options.recorder) {
    if (Status began = options.recorder->Begin(*rig_config); !began.ok()) return began;
  }
  auto mapping = RunMappingSession({&spec, &*world, &*rig, shared_vocabulary, options.progress,
                                    options.deadline, options.recorder});
  if (!mapping.ok()) return mapping.status();
  Report(options, "saving maps");
  const Status saved = SaveMaps(spec, options.out_dir, *mapping);
  if (!saved.ok()) return saved;
  RunResult session_timing;
  auto later_sessions = RunLaterSessions(spec, *world, *rig_config, *mapping, shared_vocabulary,
                                         options, &session_timing);
  if (!later_sessions.ok()) return later_sessions.status();

  // Relocalize as a restarted robot would: from the files.
  auto relocalizer = LoadRelocalizer(spec, options.out_dir, shared_vocabulary);
  if (!relocalizer.ok()) return relocalizer.status();
  auto start = Clock::now();
  auto localizers = MakeLocalizers(spec, options.out_dir);
  if (!localizers.ok()) return localizers.status();
  const double localizer_load_ms = MsSince(start);
  auto attempt_poses = AttemptPoses(spec, *world, mapping->path_W);
  if (!attempt_poses.ok()) return attempt_poses.status();
  SensorRig* reloc_rig = &*rig;
  std::optional<SensorRig> changed_rig;
  if (!spec.relocalization.scene_changes.empty()) {
    auto changed = ApplySceneChanges(*world, spec.relocalization.scene_changes, spec.seed, spec.file);
    if (!changed.ok()) return changed.status();
    auto created = SensorRig::Create(*rig_config, changed->geometry);
    if (!created.ok()) return Status::Error(spec.rig_file + ": " + created.message());
    changed_rig.emplace(std::move(*created));
    reloc_rig = &*changed_rig;
  }
  RelocalizationContext reloc{&spec,
                              &*world,
                              reloc_rig,
                              &*mapping,
                              localizers->primary.get(),
                              &*relocalizer,
                              localizers->global_search.get(),
                              options.progress,
                              options.deadline,
                              options.recorder};
  auto outputs = RunRelocalizationSession(reloc, *attempt_poses);
  if (!outputs.ok()) return outputs.status();
  if (options.recorder) {
    if (Status finished = options.recorder->Finish(); !finished.ok()) return finished;
  }
  // The same attempts against the first session's map: what the later sessions changed.
  std::optional<FirstSessionMapMetrics> first_session_map;
  if (!spec.sessions.empty()) {
    Report(options, "relocalizing on the first session's map");
    auto first_relocalizer = Relocalizer::Load(
        spec.relocalizer, (fs::path(options.out_dir) / kFirstSessionMapFile).string(),
        shared_vocabulary);
    if (!first_relocalizer.ok()) return first_relocalizer.status();
    RelocalizationContext first_reloc = reloc;
    first_reloc.relocalizer = &*first_relocalizer;
    first_reloc.global_search = nullptr;  // the same LiDAR-only search: run once
    first_reloc.recorder = nullptr;
    auto first_outputs = RunRelocalizationSession(first_reloc, *attempt_poses);
    if (!first_outputs.ok()) return first_outputs.status();
    first_session_map =
        FirstSessionMetrics(Evaluate(spec, *world, *mapping, *first_outputs, nullptr).metrics);
  }

  RunResult result = Evaluate(spec, *world, *mapping, *outputs, localizers->global_search.get());
  result.sessions = std::move(*later_sessions);
  result.first_session_map = first_session_map;
  for (const auto& [stage, ms] : session_timing.timing_ms) result.timing_ms[stage] = ms;
  AddTiming(*mapping, *outputs, &result);
  result.timing_ms["lidar_map_load"] = localizer_load_ms;
  AddAttemptNotes(*outputs, &result);
  Report(options, "writing outputs");
  // 3d: the report's map is the cloud's top view.
  const bool is_3d = spec.primary_localizer.kind == LocalizerKind::k3D;
  const GridMap top_view = is_3d ? CloudTopView(mapping->cloud_W) : GridMap();
  const Status written =
      WriteRunOutputs(options.out_dir, result, is_3d ? &top_view : &mapping->grid,
                      relocalizer->object_map(), mapping->path_W);
  if (!written.ok()) return written;
  return result;
}

}  // namespace vireloc::sim
