// `vireloc run`: one scenario end to end, headless. Loads the world and the rig,
// runs the mapping session, saves the maps (atomically) into the output folder,
// reloads them from disk as a robot would after a restart, runs the relocalization
// session against them, evaluates against ground truth and writes the outputs
// ARCHITECTURE.md lists: summary.json, attempts.csv, groundtruth.tum, estimate.tum,
// report.html (plus the maps: visual_map.vmap, and lidar_map.yaml/.pgm for the 2d
// localizer or lidar_map.pcd for the 3d one).
#pragma once

#include <string>

#include "sim/scenario/evaluation/run_result.hpp"
#include "sim/scenario/session/mapping_session.hpp"
#include "sim/scenario/spec/scenario_spec.hpp"
#include "vireloc/object_map.hpp"
#include "vireloc/relocalizer.hpp"

namespace vireloc::sim {

struct RunOptions {
  std::string out_dir;
  std::string vocabulary_file;  // empty: the default vocabulary the build trained
  ProgressCallback progress;    // may be empty
  Deadline deadline;            // `--max-minutes`: the run stops with an error past it
  // Optional: records every mapping frame and attempt (`--record-bag`); Begin and
  // Finish are called here, Finish only when the sessions succeeded.
  SessionRecorder* recorder = nullptr;
};

// File names inside the output folder.
inline constexpr const char* kVisualMapFile = "visual_map.vmap";
inline constexpr const char* kGridMapFile = "lidar_map.yaml";
inline constexpr const char* kPointCloudMapFile = "lidar_map.pcd";  // 3d (ndt_point_cloud_3d.hpp)
// With `sessions:`: the visual map as the first session left it (kVisualMapFile is the
// map after every session).
inline constexpr const char* kFirstSessionMapFile = "visual_map.session1.vmap";

// Runs the scenario. An error means the run could not happen (bad scene, rig,
// lighting, offset path off the map, unreadable vocabulary or map file ...): the
// message names the file and field. Threshold failures are not errors: they are in
// the result (RunResult::AllThresholdsPass).
Result<RunResult> RunScenario(const ScenarioSpec& spec, const RunOptions& options);

// The Relocalizer over the visual map saved in out_dir, as the relocalization session
// uses it. Errors (missing, truncated, corrupted, wrong version, other vocabulary)
// name the file.
Result<Relocalizer> LoadRelocalizer(const ScenarioSpec& spec, const std::string& out_dir,
                                    std::shared_ptr<const Vocabulary> vocabulary);

// Writes summary.json, attempts.csv, the two TUM files and report.html into out_dir,
// each atomically.
Status WriteRunOutputs(const std::string& out_dir, const RunResult& result, const GridMap* grid,
                       const ObjectMap& objects, const Polyline2d& mapping_path_W);

}  // namespace vireloc::sim
