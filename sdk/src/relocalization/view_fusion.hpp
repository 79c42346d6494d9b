// Multi-view relocalization: the guesses of several views (the robot turning in place,
// or moving a little, while lost) moved to the current base through the odometry, and
// ranked by how many views agree on them. The rule is the Relocalizer's (relocalizer.hpp,
// Relocalize with past views); this file implements it.
#pragma once

#include <optional>
#include <vector>

#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

// A guess of a view taken at X_BnowBthen (the base then, in the base frame now) as a
// guess of the base now; nullopt for a guess of unknown heading when the robot moved
// (its position now depends on the heading nobody knows).
std::optional<PoseGuess> MoveToNow(const PoseGuess& guess, const Pose& X_BnowBthen);

// per_view[v]: view v's guesses, best first, already moved to now (view 0 = now).
// Every guess gets `views`: the number of views with a guess within `window` of it (the
// heading compared only when both know it), its view_agreement and its credibility anew;
// ordered by views, then by the rank within its own view, then by view, and that order
// then by place credibility (OrderByPlaceCredibility) when credibility.order_guesses;
// de-duplicated and cut to top_k.
std::vector<PoseGuess> FuseViews(const std::vector<std::vector<PoseGuess>>& per_view,
                                 const LocalizerWindow& window, int top_k,
                                 const CredibilityOptions& credibility);

}  // namespace vireloc::internal
