// How the add-on's ranked guesses become the LiDAR localizer's seeds. A guess from
// an upward (ceiling) camera fixes the position but not the heading: the ceiling
// looks the same from every heading and ORB matching is rotation-invariant, so the
// keyframe's recorded heading is only the heading the mapping path had there. Such
// a guess is expanded into seeds at the same position whose headings tile the
// circle with the localizer's angular window (the keyframe's heading first), and
// the LiDAR check decides which heading, if any, is right. Forward-camera and
// object guesses stay one seed each: their views do fix the heading.
#pragma once

#include <vector>

#include "sim/scenario/guess_merge.hpp"
#include "vireloc/frames.hpp"

namespace vireloc::sim {

struct LocalizerSeeds {
  std::vector<Pose> seeds_X_WB;  // in the order the localizer should try them
  std::vector<int> guess_rank;   // per seed: the index of the guess it came from
};

// camera_X_BC: the rig's cameras (camera C in base B, OpenCV frame: z is the optical
// axis), indexed by RankedGuess::camera_id. A camera whose optical axis rises at
// least min_elevation_deg above the floor plane counts as upward. window_deg: the
// localizer's angular half-window (> 0); the headings are 360 / (2 window) apart.
LocalizerSeeds SeedsFromGuesses(const std::vector<RankedGuess>& guesses,
                                const std::vector<Pose>& camera_X_BC, double window_deg,
                                double min_elevation_deg = 45.0);

}  // namespace vireloc::sim
