// How the ranked guesses become the LiDAR localizer's seeds. A guess whose heading is
// unknown (an upward camera's: the ceiling looks the same from every heading and ORB
// matching is rotation-invariant, so the keyframe's recorded heading is only the
// heading the mapping path had there) becomes seeds at the same position whose
// headings tile the circle with the localizer's angular window, the keyframe's heading
// first; the LiDAR check decides which heading, if any, is right. Other guesses stay
// one seed each.
#pragma once

#include <vector>

#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

struct LocalizerSeeds {
  std::vector<Pose> seeds_X_WB;  // in the order the localizer should try them
  std::vector<int> guess_rank;   // per seed: the index of the guess it came from
};

// window_deg: the localizer's angular half-window (> 0); headings 360 / (2 window) apart.
LocalizerSeeds SeedsFromGuesses(const std::vector<PoseGuess>& guesses, double window_deg);

// Whether a camera mounted at X_BC (OpenCV frame: z the optical axis) looks up: its
// axis rises at least min_elevation_deg above the floor plane.
bool IsUpwardCamera(const Pose& X_BC, double min_elevation_deg);

}  // namespace vireloc::internal
