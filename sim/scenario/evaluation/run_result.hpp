// Everything one scenario run produced, and its two tabular outputs: summary.json
// (the contract in ARCHITECTURE.md) and attempts.csv (one row per attempt); guesses.csv
// is guesses_csv.hpp.
// Wall-clock numbers live only under the summary's `timing` key, so a determinism
// check compares the summary with that one key removed.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/evaluation/scenario_metrics.hpp"
#include "sim/scenario/session/path_geometry.hpp"

namespace vireloc::sim {

// Facts about the mapping session, for the summary and the report.
struct MappingStats {
  int frames = 0;
  int keyframes = 0;  // in the visual map (points)
  int map_points = 0;  // triangulated, per keyframe feature (MapperSummary::triangulated_points)
  int objects = 0;    // in the object map
  double path_length_m = 0;
  int spins = 0;  // turns in place driven and captured (mapping.path.spin_every_m)
  // The primary SLAM's error over the mapping frames (its estimate, drift and jitter,
  // against the truth): what the map's distortion is made of.
  double slam_error_m_p50 = 0;
  double slam_error_m_max = 0;
  double slam_error_deg_max = 0;
  int slam_loop_closures = 0;
  std::string visual_map_file;  // relative to the output folder
  std::string grid_map_file;
};

// One later mapping session (`sessions:`): what the Mapper did, and, for the objects
// the scene moved, whether the map followed them (within kSessionObjectRadiusM of the
// true centre in the map frame, same label: at the new place, and none left at the old).
struct LaterSessionStats {
  std::string name;
  int frames = 0;
  int keyframes = 0;        // in the map after it
  int keyframes_added = 0;  // by it
  int skipped_known_view = 0;
  int objects = 0;  // in the map after it
  int objects_reestimated = 0, objects_retired = 0, objects_added = 0;
  int moved_objects = 0;  // moved objects the session detected in >= min_map_observations frames
  int moved_at_new_place = 0;              // ... with a map object at the new place
  int moved_left_at_old_place = 0;         // ... still with a map object at the old place
  double moved_new_place_error_m_p50 = 0;  // ... nearest same-label map object to the new place
  int removed_objects = 0;                 // removed objects the map held before the session
  int removed_left_in_map = 0;             // ... that it still holds after
};
inline constexpr double kSessionObjectRadiusM = 0.15;

// Relocalization against the first session's map, the same attempts as the run's
// (which use the map after every session): what incremental mapping changed.
struct FirstSessionMapMetrics {
  double success_rate = 0, wrong_accept_rate = 0;
  Shares shares;  // the top guess's
  std::optional<Shares> points_shares, objects_shares;
};

struct RunResult {
  std::string scenario;
  std::uint64_t seed = 0;
  FeatureMode features = FeatureMode::kPoints;
  bool kidnap = false;
  std::string baseline_seeding;        // "last known pose" etc; empty without a baseline
  std::string baseline_global_search;  // what the global search covered; empty without one
  int view_count = 1;                  // views per attempt (multi-view relocalization)
  double view_turn_deg = 0;            // the turn in place between them
  MappingStats mapping;
  Polyline2d mapping_path_W;
  std::vector<AttemptRecord> attempts;
  RunMetrics metrics;
  std::vector<LaterSessionStats> sessions;                  // with `sessions:` only
  std::optional<FirstSessionMapMetrics> first_session_map;  // idem
  std::vector<ThresholdResult> thresholds;
  std::map<std::string, double> timing_ms;  // total per stage
  std::vector<std::string> notes;           // pieces that were unavailable, and why

  // Every threshold holds, or fails as its scenario declares (expected_failure): the
  // run exits 0 then, and the regression suite says which expected failures now pass.
  bool AllThresholdsPass() const;
};

// The name of the key holding wall-clock timings (excluded from determinism checks).
constexpr const char* kTimingKey = "timing";

nlohmann::json SummaryJson(const RunResult& result);
std::string AttemptsCsv(const std::vector<AttemptRecord>& attempts);

// A number as the run's CSV files write it: 4 decimals, empty when missing (not finite).
std::string CsvCell(double value);

}  // namespace vireloc::sim
