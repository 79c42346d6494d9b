// Keyframe storage and the inverted index, private to the SDK. Memory matters (10,000
// keyframes x 1000 features must stay well under 600 MB), so a keyframe keeps its
// features reordered by direct-index node (the grouping needs no index array), and
// its BoW weights live only in the inverted index. Not thread-safe by itself: the
// VisualMap's lock guards it.
#pragma once

#include <cstdint>
#include <vector>

#include "points/guided_matcher.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/orb_features.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::internal {

struct StoredKeyframe {
  double timestamp_s = 0;
  std::int32_t camera_id = 0;
  std::uint32_t word_count = 0;
  Pose X_WB = Pose::Identity();
  Pose X_BC = Pose::Identity();
  std::vector<Keypoint> keypoints;         // grouped by direct-index node
  std::vector<OrbDescriptor> descriptors;  // same order
  std::vector<std::uint32_t> group_nodes;  // sorted node ids
  std::vector<std::uint32_t> group_begin;  // group_nodes.size() + 1 offsets
};

struct Posting {
  std::uint32_t keyframe;
  float weight;
};

struct QueryCandidate {
  std::uint32_t keyframe = 0;
  float score = 0;  // DBoW2 L1 score in [0, 1]
  std::uint32_t shared_words = 0;
};

struct QueryOptions {
  double min_shared_word_ratio = 0.8;  // of the best keyframe's shared-word count
  double min_score = 0.0;
  int max_candidates = 20;
};

struct QueryStats {
  std::uint32_t keyframes_sharing_words = 0;
  std::uint32_t max_shared_words = 0;
  float best_score = 0;
};

class KeyframeDatabase {
 public:
  explicit KeyframeDatabase(std::uint32_t word_count) : inverted_(word_count) {}

  // Stores a keyframe whose features are in group order and indexes its BoW vector.
  std::uint32_t Add(StoredKeyframe keyframe, const BowVector& bow);

  // Candidates sharing words with `bow`, best score first (shared-word filter, then
  // the best max_candidates by score).
  std::vector<QueryCandidate> Query(const BowVector& bow, const QueryOptions& options,
                                    QueryStats* stats) const;

  // Every keyframe's BoW vector, rebuilt from the inverted index in one sweep.
  std::vector<BowVector> AllBowVectors() const;
  BowVector BowOf(std::uint32_t keyframe) const;

  std::size_t size() const { return keyframes_.size(); }
  const StoredKeyframe& keyframe(std::uint32_t index) const { return keyframes_[index]; }
  std::size_t MemoryBytes() const;
  // Drops the spare capacity growth left in the posting lists (after a bulk load).
  void ShrinkToFit();

 private:
  std::vector<StoredKeyframe> keyframes_;
  std::vector<std::vector<Posting>> inverted_;  // per word
};

// A stored keyframe's features as the guided matcher reads them (no copy).
inline GroupedFeatures GroupedView(const StoredKeyframe& k) {
  GroupedFeatures view;
  view.keypoints = k.keypoints.data();
  view.descriptors = k.descriptors.data();
  view.group_nodes = k.group_nodes.data();
  view.group_begin = k.group_begin.data();
  view.group_count = static_cast<std::uint32_t>(k.group_nodes.size());
  return view;
}

// Reorders features by the direct-index groups of `groups` into a StoredKeyframe.
StoredKeyframe MakeStoredKeyframe(const OrbFeatures& features, const FeatureGroups& groups);

}  // namespace vireloc::internal
