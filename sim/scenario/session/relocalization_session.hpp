// The relocalization session: where the robot is put (spots along a path offset
// from the mapping path, or random free-space kidnap spots), and per spot what a
// lost robot does: capture at its true pose, hand the SDK's Relocalizer only the
// images and detections, and let the primary LiDAR localizer verify its ranked
// guesses with the current scan (Relocalizer::TryGuesses). Kidnap runs also seed the localizer
// the way a robot without the add-on would (its last known pose, then the map
// origin). Nothing here compares with ground truth: that is scenario_evaluation.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "sim/localizer/global_search.hpp"
#include "sim/scenario/session/mapping_session.hpp"
#include "vireloc/primary_localizer.hpp"
#include "vireloc/relocalizer.hpp"

namespace vireloc::sim {

// What one attempt produced. X_WB_true is where the harness put the robot (for the
// sensors), X_MB_true the same pose in the SLAM's map frame (slam_map_frame.hpp: what
// the guesses are judged against); everything else came from sensors and the SDK.
struct AttemptOutput {
  int index = 0;
  double time_s = 0;
  Pose X_WB_true = Pose::Identity();
  Pose X_MB_true = Pose::Identity();
  std::vector<PoseGuess> point_guesses;   // sorted, deduplicated
  std::vector<PoseGuess> object_guesses;  // sorted, deduplicated
  std::vector<PoseGuess> guesses;         // what the localizer was given, best first
  PrimaryLocalization final;
  bool visual_check = false;             // the LiDAR stage's accepts were checked
  std::optional<PoseCheck> final_check;  // the visual check of `final` (accepted, check on)
  // Accepted poses not believed (VerifiedPose::refused), and the first accepted pose:
  // what the robot would have believed without the check.
  std::vector<VerifiedPose::Refusal> refused;
  std::optional<PrimaryLocalization> first_accepted;
  // Multi-view attempts: the last view alone, relocalized and checked the same way.
  std::optional<PrimaryLocalization> single_view;
  std::optional<PrimaryLocalization> baseline;         // last known pose, then the map origin
  std::optional<PrimaryLocalization> baseline_global;  // the whole map at every heading
  double baseline_global_ms = 0;
  // The global search's accepted pose failed the visual check (check on): what a
  // LiDAR-only robot with the add-on's check would conclude.
  bool baseline_global_refused = false;
  double capture_ms = 0, points_ms = 0, objects_ms = 0, localizer_ms = 0;
  std::vector<std::string> notes;  // SDK reasons when a pipeline found nothing
  int usable_detections = 0;       // what the SDK's object pipeline could use
  // Sensor truth, for evaluation only: the detectable instances with enough visible
  // pixels in some camera for the detector to see them (its min_visible_px), ascending.
  std::vector<std::uint32_t> visible_object_ids;
};

struct RelocalizationContext {
  const ScenarioSpec* spec = nullptr;
  const World* world = nullptr;
  SensorRig* rig = nullptr;  // the relocalization-time scene (changes applied)
  const MappingOutput* mapping = nullptr;
  const PrimaryLocalizer* localizer = nullptr;
  const Relocalizer* relocalizer = nullptr;       // over the saved map, as loaded
  const GlobalSearch* global_search = nullptr;    // kidnap runs: the LiDAR-only search
  ProgressCallback progress;
  Deadline deadline;  // checked before every attempt
  SessionRecorder* recorder = nullptr;  // optional: gets every attempt's last view
};

// Where the attempts happen, in order. Offset mode: evenly along the offset path,
// checked inside the map (error naming relocalization.offset_m). Kidnap mode: seeded
// uniform free spots with random headings.
Result<std::vector<Pose>> AttemptPoses(const ScenarioSpec& spec, const World& world,
                                       const Polyline2d& mapping_path_W);

Result<std::vector<AttemptOutput>> RunRelocalizationSession(
    const RelocalizationContext& context, const std::vector<Pose>& attempt_poses_X_WB);

// The pose a robot without the add-on would start its LiDAR search from (the second
// baseline; the first is a GlobalSearch of the whole map).
constexpr const char* kBaselineSeeding = "last known pose, then map origin";

}  // namespace vireloc::sim
