#include "sim/scenario/evaluation/scenario_evaluation.hpp"

namespace vireloc::sim {
namespace {

PoseError TopError(const Pose& X_MB_true, const std::vector<PoseGuess>& guesses) {
  return guesses.empty() ? PoseError{} : ComparePoses(X_MB_true, guesses.front().X_WB);
}

// The guess closest in position (the one a perfect re-ranking would put first).
PoseError BestError(const Pose& X_MB_true, const std::vector<PoseGuess>& guesses) {
  PoseError best;
  for (const PoseGuess& guess : guesses) {
    const PoseError error = ComparePoses(X_MB_true, guess.X_WB);
    if (error.position_m < best.position_m) best = error;
  }
  return best;
}

// What the credibility predicts: the guess lies within the localizer's window of the
// truth (the heading compared only when the guess knows it).
std::vector<GuessOutcome> JudgeGuesses(const Pose& X_MB_true, const std::vector<PoseGuess>& guesses,
                                       const LocalizerWindow& window) {
  std::vector<GuessOutcome> outcomes;
  for (const PoseGuess& guess : guesses) {
    GuessOutcome outcome{guess, ComparePoses(X_MB_true, guess.X_WB)};
    outcome.within_window = outcome.error.position_m <= window.distance_m &&
                            (!guess.heading_known || outcome.error.angle_deg <= window.angle_deg);
    outcomes.push_back(outcome);
  }
  return outcomes;
}

bool Success(const PoseError& error) { return error.within(kSuccessMaxM, kSuccessMaxDeg); }

std::string CameraCells(const PoseCheck& check) {
  std::string cells;
  for (const CameraCheck& camera : check.cameras) {
    if (!cells.empty()) cells += ' ';
    cells += std::to_string(camera.matched_points) + "/" + std::to_string(camera.predicted_points);
  }
  return cells;
}

// The attempt as it would have ended without the visual check, and what the check did.
void EvaluateVisualCheck(const AttemptOutput& output, AttemptRecord* record) {
  if (const std::optional<PrimaryLocalization>& first = output.first_accepted) {
    record->unchecked_error = ComparePoses(output.X_MB_true, first->X_WB);
    record->unchecked_success = Success(record->unchecked_error);
    record->unchecked_wrong_accept = IsWrongAccept(true, record->unchecked_error);
  }
  record->refusals = static_cast<int>(output.refused.size());
  for (const VerifiedPose::Refusal& refusal : output.refused) {
    record->refusals_of_right_poses +=
        !IsWrongAccept(true, ComparePoses(output.X_MB_true, refusal.localization.X_WB));
  }
  if (output.final_check) {
    record->check_verdict = ToString(output.final_check->verdict);
    record->check_cameras = CameraCells(*output.final_check);
  } else if (!output.refused.empty()) {
    record->check_cameras = CameraCells(output.refused.back().check);
  }
  if (output.baseline_global && output.visual_check) {
    const bool refused = output.baseline_global_refused;
    record->baseline_global_refused = refused;
    record->baseline_global_checked_success = !refused && record->baseline_global_success;
    record->baseline_global_checked_wrong_accept = !refused && record->baseline_global_wrong_accept;
  }
}

}  // namespace

AttemptRecord EvaluateAttempt(const AttemptOutput& output, const LocalizerWindow& window) {
  AttemptRecord record;
  record.index = output.index;
  record.time_s = output.time_s;
  record.X_MB_true = output.X_MB_true;
  record.guesses = static_cast<int>(output.guesses.size());
  record.ranked = JudgeGuesses(output.X_MB_true, output.guesses, window);
  record.top_guess = TopError(output.X_MB_true, output.guesses);
  if (!output.guesses.empty()) record.X_WB_top_guess = output.guesses.front().X_WB;
  record.best_of_top_k = BestError(output.X_MB_true, output.guesses);
  record.top_point_guess = TopError(output.X_MB_true, output.point_guesses);
  record.top_object_guess = TopError(output.X_MB_true, output.object_guesses);
  if (!output.point_guesses.empty()) {
    record.top_point_guess_matches = output.point_guesses.front().matches;
    if (output.point_guesses.front().metric)
      record.top_point_guess_inliers = output.point_guesses.front().inliers;
  }
  if (!output.object_guesses.empty()) {
    record.top_object_guess_mean_iou = 1.0 - output.object_guesses.front().score;
    record.top_object_guess_inliers = output.object_guesses.front().matches;
  }
  record.usable_detections = output.usable_detections;
  if (output.final.found) {
    record.accepted_rank = output.final.guess_index;
    record.X_WB_final = output.final.X_WB;
    record.final_error = ComparePoses(output.X_MB_true, output.final.X_WB);
    record.success = Success(record.final_error);
    record.wrong_accept = IsWrongAccept(true, record.final_error);
  }
  if (output.baseline) {
    record.baseline_error = output.baseline->found
                                ? ComparePoses(output.X_MB_true, output.baseline->X_WB)
                                : PoseError{};
    record.baseline_success = output.baseline->found && Success(*record.baseline_error);
    record.baseline_wrong_accept = IsWrongAccept(output.baseline->found, *record.baseline_error);
  }
  if (output.baseline_global) {
    const PrimaryLocalization& global = *output.baseline_global;
    record.baseline_global_error =
        global.found ? ComparePoses(output.X_MB_true, global.X_WB) : PoseError{};
    record.baseline_global_success = global.found && Success(*record.baseline_global_error);
    record.baseline_global_wrong_accept =
        IsWrongAccept(global.found, *record.baseline_global_error);
    record.baseline_global_ms = output.baseline_global_ms;
  }
  EvaluateVisualCheck(output, &record);
  if (output.single_view) {
    const PrimaryLocalization& single = *output.single_view;
    const PoseError error =
        single.found ? ComparePoses(output.X_MB_true, single.X_WB) : PoseError{};
    record.single_view_success = single.found && Success(error);
    record.single_view_wrong_accept = IsWrongAccept(single.found, error);
  }
  record.timing = {output.capture_ms, output.points_ms, output.objects_ms, output.localizer_ms};
  return record;
}

}  // namespace vireloc::sim
