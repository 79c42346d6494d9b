// Which of several poses the LiDAR localizer accepted to believe. When it accepts more
// than one place for one scan, the scan cannot tell them apart (a corridor, identical
// rooms): the images decide. Of the places whose check is consistent, the one whose map
// points found their features in the larger share wins when that share is higher than
// the runner-up's beyond chance (a two-proportion z-test at z >= 2: the furniture all
// identical rooms share matches in both, the picture only in the right one); a tie, or no
// consistent place at all, is ambiguous and nothing is believed. VisualCheckOptions
// (relocalizer.hpp) states the rule for users.
#pragma once

#include <string>
#include <vector>

#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

struct CheckedAccept {
  PrimaryLocalization localization;  // guess_index: the guess's, as in VerifiedPose
  PoseCheck check;
};

struct Arbitration {
  int chosen = -1;  // into the accepts; -1: none believed
  // The accepts not believed, with why: "inconsistent", "unverified" (refuse_unverified),
  // "ambiguous" (no place clearly best), "outranked" (another place fitted better).
  // Accepts at a place an earlier accept already stands for are neither.
  std::vector<std::pair<int, std::string>> set_aside;
};

// A seed this close to a pose the localizer accepted (0.3 m, 5 deg: a duplicate guess)
// converges to it again:
// it is not tried for another place.
bool AtAcceptedPose(const Pose& seed_X_WB, const Pose& accepted_X_WB);

// The matched share of the predicted points over the cameras with evidence; -1 without.
double MatchedShare(const PoseCheck& check, int* predicted = nullptr);

Arbitration Arbitrate(const std::vector<CheckedAccept>& accepts, const LocalizerWindow& window,
                      const VisualCheckOptions& options);

}  // namespace vireloc::internal
