// Ranking within one pipeline across cameras, and the merge of the two pipelines'
// lists into the one list the primary localizer tries. The rule is the Relocalizer's
// (relocalizer.hpp states it); this file implements it.
#pragma once

#include <vector>

#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

// Points from several cameras: metric guesses first, then by score (PnP inliers, or
// matched features), descending (stable: camera order breaks ties). Objects: by score,
// ascending.
std::vector<PoseGuess> SortPointGuesses(std::vector<PoseGuess> guesses);
std::vector<PoseGuess> SortObjectGuesses(std::vector<PoseGuess> guesses);

// Both lists must be sorted already. Either may be empty. `window`: how near a point
// guess must be for an object guess to count as corroborated (the primary localizer's
// search window: a guess that near converges to the same pose).
std::vector<PoseGuess> MergeGuesses(const std::vector<PoseGuess>& points,
                                    const std::vector<PoseGuess>& objects,
                                    double object_trust_score, int top_k,
                                    const LocalizerWindow& window = {});

// Within the localizer's window of each other (a seed at one converges to the other); the
// heading is compared only with `compare_heading`.
bool WithinWindow(const Pose& a, const Pose& b, const LocalizerWindow& window,
                  bool compare_heading = true);

// Two guesses within the localizer's window of each other, the heading compared only when
// both know it.
bool GuessesAgree(const PoseGuess& a, const PoseGuess& b, const LocalizerWindow& window);

// The same guess twice (0.3 m, 5 deg).
bool IsDuplicate(const Pose& a, const Pose& b);

// Drops duplicates (0.3 m, 5 deg) keeping the first, then cuts to top_k.
std::vector<PoseGuess> Deduplicate(const std::vector<PoseGuess>& guesses, int top_k);

}  // namespace vireloc::internal
