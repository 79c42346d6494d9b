// Merging the two pipelines' pose guesses into the one ranked list the primary
// localizer tries (feature mode `both`), and the multi-camera merge within one
// pipeline.
//
// The rule for `both` (also in docs/scenarios.md):
//   * Object guesses are metric camera poses (P3P, refined on the IoU of projected
//     ellipsoids); point guesses are recorded keyframe poses, which carry the distance
//     between the mapping and the relocalization path. So a trustworthy object guess
//     comes first: its IoU score (mean of 1 - IoU, lower is better) is at most
//     `object_trust_score`, and a point guess lies within the primary localizer's
//     search window of it (AgreementWindow; by default 5 m, 30 deg). A good score alone is not
//     enough: with repeated objects (desks in rows) a wrong place fits its own few boxes well, even
//     four or five of them at the relocalizer's loose inlier IoU; place recognition is what the
//     points are good at, metric precision what the objects add.
//   * The rest are interleaved by rank, starting with points (the more reliable
//     pipeline when objects are weak): P1, O1, P2, O2, ... Object guesses that
//     explain fewer than 3 detections (a ground robot's two-object poses) are the
//     weakest evidence: two boxes fit many places among like objects. They follow
//     after all others.
//   * A guess within 0.3 m and 5 deg of an earlier one is a duplicate and dropped;
//     the list is cut to top_k.
#pragma once

#include <cmath>
#include <vector>

#include "vireloc/frames.hpp"

namespace vireloc::sim {

enum class GuessSource { kPoints, kObjects };

struct RankedGuess {
  Pose X_WB = Pose::Identity();
  GuessSource source = GuessSource::kPoints;
  double score = 0;  // points: matched features (higher better); objects: 1 - IoU mean (lower better)
  int camera_id = 0;
  int support = 0;  // objects: the detections the pose explains (inliers); points: unused
};

// Points from several cameras: by matched features, descending (stable: camera order
// breaks ties). Objects: by score, ascending.
std::vector<RankedGuess> SortPointGuesses(std::vector<RankedGuess> guesses);
std::vector<RankedGuess> SortObjectGuesses(std::vector<RankedGuess> guesses);

// How near a point guess must be for an object guess to count as corroborated: the
// primary localizer's search window (a guess that near converges to the same pose).
struct AgreementWindow {
  double distance_m = 5.0;
  double angle_rad = 30.0 * M_PI / 180.0;
};

// Both lists must be sorted already. Either may be empty.
std::vector<RankedGuess> MergeGuesses(const std::vector<RankedGuess>& points,
                                      const std::vector<RankedGuess>& objects, double object_trust_score,
                                      int top_k, const AgreementWindow& window = {});

// Drops duplicates (0.3 m, 5 deg) keeping the first, then cuts to top_k.
std::vector<RankedGuess> Deduplicate(const std::vector<RankedGuess>& guesses, int top_k);

}  // namespace vireloc::sim
