#include "map/keyframe_database.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::internal {

StoredKeyframe MakeStoredKeyframe(const OrbFeatures& features, const FeatureGroups& groups) {
  StoredKeyframe keyframe;
  keyframe.keypoints.reserve(groups.features.size());
  keyframe.descriptors.reserve(groups.features.size());
  for (std::uint32_t index : groups.features) {
    keyframe.keypoints.push_back(features.keypoints[index]);
    keyframe.descriptors.push_back(features.descriptors[index]);
  }
  keyframe.group_nodes = groups.node_ids;
  keyframe.group_begin = groups.group_begin;
  return keyframe;
}

std::uint32_t KeyframeDatabase::Add(StoredKeyframe keyframe, const BowVector& bow) {
  const auto index = static_cast<std::uint32_t>(keyframes_.size());
  keyframe.word_count = static_cast<std::uint32_t>(bow.size());
  keyframe.keypoints.shrink_to_fit();
  keyframe.descriptors.shrink_to_fit();
  keyframe.group_nodes.shrink_to_fit();
  keyframe.group_begin.shrink_to_fit();
  keyframes_.push_back(std::move(keyframe));
  for (const BowEntry& entry : bow) inverted_[entry.word].push_back({index, entry.weight});
  return index;
}

std::vector<QueryCandidate> KeyframeDatabase::Query(const BowVector& bow,
                                                    const QueryOptions& options,
                                                    QueryStats* stats) const {
  // Dense accumulators indexed by keyframe (a std::map here is what makes the
  // classic implementation slow), plus the list of keyframes touched.
  const std::size_t n = keyframes_.size();
  std::vector<float> sum(n, 0.0f);
  std::vector<std::uint32_t> shared(n, 0);
  std::vector<std::uint32_t> touched;
  for (const BowEntry& entry : bow) {
    if (entry.word >= inverted_.size()) continue;
    const float q = entry.weight;
    for (const Posting& posting : inverted_[entry.word]) {
      if (shared[posting.keyframe]++ == 0) touched.push_back(posting.keyframe);
      // a + b - |a - b| = 2 min(a, b): the shared-word part of the L1 distance.
      sum[posting.keyframe] += q + posting.weight - std::abs(q - posting.weight);
    }
  }
  std::uint32_t max_shared = 0;
  for (std::uint32_t k : touched) max_shared = std::max(max_shared, shared[k]);
  const auto min_shared = static_cast<std::uint32_t>(
      std::max(1.0, std::ceil(options.min_shared_word_ratio * max_shared)));
  std::vector<QueryCandidate> candidates;
  float best_score = 0;
  for (std::uint32_t k : touched) {
    const float score = 0.5f * sum[k];
    best_score = std::max(best_score, score);
    if (shared[k] >= min_shared && score >= options.min_score) {
      candidates.push_back({k, score, shared[k]});
    }
  }
  auto better = [](const QueryCandidate& a, const QueryCandidate& b) {
    return a.score != b.score ? a.score > b.score : a.keyframe < b.keyframe;
  };
  const std::size_t keep = std::min<std::size_t>(candidates.size(),
                                                 std::max(0, options.max_candidates));
  std::partial_sort(candidates.begin(), candidates.begin() + keep, candidates.end(), better);
  candidates.resize(keep);
  if (stats) *stats = {static_cast<std::uint32_t>(touched.size()), max_shared, best_score};
  return candidates;
}

std::vector<BowVector> KeyframeDatabase::AllBowVectors() const {
  std::vector<BowVector> vectors(keyframes_.size());
  for (std::size_t k = 0; k < keyframes_.size(); ++k) vectors[k].reserve(keyframes_[k].word_count);
  // Words ascend, so every vector comes out sorted.
  for (std::uint32_t word = 0; word < inverted_.size(); ++word) {
    for (const Posting& posting : inverted_[word]) {
      vectors[posting.keyframe].push_back({word, posting.weight});
    }
  }
  return vectors;
}

BowVector KeyframeDatabase::BowOf(std::uint32_t keyframe) const {
  BowVector bow;
  for (std::uint32_t word = 0; word < inverted_.size(); ++word) {
    const auto& list = inverted_[word];
    // Postings are appended in keyframe order: binary search.
    auto it = std::lower_bound(list.begin(), list.end(), keyframe,
                               [](const Posting& p, std::uint32_t k) { return p.keyframe < k; });
    if (it != list.end() && it->keyframe == keyframe) bow.push_back({word, it->weight});
  }
  return bow;
}

void KeyframeDatabase::ShrinkToFit() {
  keyframes_.shrink_to_fit();
  for (auto& list : inverted_) list.shrink_to_fit();
}

std::size_t KeyframeDatabase::MemoryBytes() const {
  std::size_t bytes = keyframes_.capacity() * sizeof(StoredKeyframe) +
                      inverted_.capacity() * sizeof(std::vector<Posting>);
  for (const StoredKeyframe& k : keyframes_) {
    bytes += k.keypoints.capacity() * sizeof(Keypoint) +
             k.descriptors.capacity() * sizeof(OrbDescriptor) +
             (k.group_nodes.capacity() + k.group_begin.capacity()) * sizeof(std::uint32_t);
  }
  for (const auto& list : inverted_) bytes += list.capacity() * sizeof(Posting);
  return bytes;
}

}  // namespace vireloc::internal
