// The credibility of each guess (credibility.hpp) in the context of its query, and the
// list ordered by it.
#pragma once

#include <vector>

#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

// Fills agreement (corroborated, rival_share, map_share) and credibility of
// both pipelines' guesses of one view; either list may be empty. `keyframes_W`: the map's
// keyframe positions (x, y).
void AnnotateGuesses(std::vector<PoseGuess>* points, std::vector<PoseGuess>* objects,
                     const std::vector<Eigen::Vector2d>& keyframes_W, const LocalizerWindow& window,
                     const CredibilityModel& model);

// Guesses within the localizer's window of each other are one hypothesis for it (a seed
// at either converges to the same pose), so credibility orders places, not guesses: each
// guess ranks by the highest credibility among the guesses agreeing with it (itself
// included), and within one place the order given (the pipelines' own: metric first,
// then by score) stands. Stable.
std::vector<PoseGuess> OrderByPlaceCredibility(std::vector<PoseGuess> ordered,
                                               const LocalizerWindow& window);

}  // namespace vireloc::internal
