// ORB matching between a query frame and one keyframe, guided by the direct index:
// only features under the same vocabulary node are compared. A match needs a
// Hamming distance under a threshold, a clear margin over the second best (ratio
// test), must be the best for its keyframe feature (one-to-one), and must agree with
// the dominant rotation between the two images (orientation histogram).
#pragma once

#include <cstdint>
#include <vector>

#include "vireloc/orb_features.hpp"

namespace vireloc::internal {

struct MatchOptions {
  int max_hamming_distance = 50;  // bits, of 256
  double ratio = 0.75;            // best < ratio * second best
  bool check_orientation = true;
  int orientation_bins = 30;      // 12 degrees each
};

// One side of a match: features with their direct-index grouping. `order` maps a
// position in the groups to the feature index (null = identity). The keyframe side
// must be in group order (order null), as stored keyframes are.
struct GroupedFeatures {
  const Keypoint* keypoints = nullptr;
  const OrbDescriptor* descriptors = nullptr;
  const std::uint32_t* group_nodes = nullptr;
  const std::uint32_t* group_begin = nullptr;  // group_count + 1 entries
  std::uint32_t group_count = 0;
  const std::uint32_t* order = nullptr;
};

struct FeatureMatch {
  std::uint32_t query;     // feature index in the query
  std::uint32_t keyframe;  // feature index in the keyframe
  int distance;
};

// Matches of the query against the keyframe, sorted by query index.
std::vector<FeatureMatch> MatchByDirectIndex(const GroupedFeatures& query,
                                             const GroupedFeatures& keyframe,
                                             const MatchOptions& options);

// The same rules over all pairs (no direct index): the exhaustive reference.
std::vector<FeatureMatch> MatchExhaustive(const OrbFeatures& query, const OrbFeatures& keyframe,
                                          const MatchOptions& options);

}  // namespace vireloc::internal
