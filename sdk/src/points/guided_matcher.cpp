#include "points/guided_matcher.hpp"

#include <algorithm>
#include <cmath>

#include "points/hamming.hpp"

namespace vireloc::internal {
namespace {

struct BestTwo {
  int best = 257;
  int second = 257;
  std::uint32_t best_index = 0;
};

VIRELOC_POPCNT_CLONES
BestTwo SearchRange(const OrbDescriptor& d, const OrbDescriptor* candidates, std::uint32_t begin,
                    std::uint32_t end) {
  BestTwo result;
  for (std::uint32_t i = begin; i < end; ++i) {
    const int distance = HammingDistance(d, candidates[i]);
    if (distance < result.best) {
      result.second = result.best;
      result.best = distance;
      result.best_index = i;
    } else if (distance < result.second) {
      result.second = distance;
    }
  }
  return result;
}

bool Passes(const BestTwo& found, const MatchOptions& options) {
  return found.best <= options.max_hamming_distance &&
         (found.second > 256 || found.best < options.ratio * found.second);
}

// Keeps, per keyframe feature, only its closest query feature.
class OneToOne {
 public:
  explicit OneToOne(std::size_t keyframe_features) : owner_(keyframe_features, -1) {}
  void Offer(std::uint32_t query, std::uint32_t keyframe, int distance) {
    const int current = owner_[keyframe];
    if (current >= 0 && matches_[current].distance <= distance) return;
    if (current >= 0) {
      matches_[current].distance = -1;  // superseded
    }
    owner_[keyframe] = static_cast<int>(matches_.size());
    matches_.push_back({query, keyframe, distance});
  }
  std::vector<FeatureMatch> Take() {
    std::vector<FeatureMatch> kept;
    for (const FeatureMatch& m : matches_) {
      if (m.distance >= 0) kept.push_back(m);
    }
    return kept;
  }

 private:
  std::vector<int> owner_;
  std::vector<FeatureMatch> matches_;
};

// Keeps the matches in the three fullest rotation bins (the second and third only
// when they hold at least a tenth of the first), as a rigid view change rotates
// every feature alike.
std::vector<FeatureMatch> OrientationConsistent(std::vector<FeatureMatch> matches,
                                                const Keypoint* query, const Keypoint* keyframe,
                                                const MatchOptions& options) {
  if (!options.check_orientation || matches.empty()) return matches;
  const int bins = std::max(1, options.orientation_bins);
  std::vector<int> bin_of(matches.size());
  std::vector<int> counts(bins, 0);
  for (std::size_t i = 0; i < matches.size(); ++i) {
    double delta = keyframe[matches[i].keyframe].angle_deg - query[matches[i].query].angle_deg;
    delta = std::fmod(delta, 360.0);  // loaders check angles; stay in range whatever comes
    if (delta < 0.0) delta += 360.0;
    if (!std::isfinite(delta)) delta = 0.0;
    bin_of[i] = std::clamp(static_cast<int>(delta * bins / 360.0), 0, bins - 1);
    ++counts[bin_of[i]];
  }
  std::vector<int> order(bins);
  for (int b = 0; b < bins; ++b) order[b] = b;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return counts[a] > counts[b]; });
  std::vector<bool> keep(bins, false);
  keep[order[0]] = true;
  for (int r = 1; r < std::min(3, bins); ++r) {
    if (counts[order[r]] * 10 >= counts[order[0]] && counts[order[r]] > 0) keep[order[r]] = true;
  }
  std::vector<FeatureMatch> kept;
  for (std::size_t i = 0; i < matches.size(); ++i) {
    if (keep[bin_of[i]]) kept.push_back(matches[i]);
  }
  return kept;
}

void SortByQuery(std::vector<FeatureMatch>* matches) {
  std::sort(matches->begin(), matches->end(),
            [](const FeatureMatch& a, const FeatureMatch& b) { return a.query < b.query; });
}

}  // namespace

std::vector<FeatureMatch> MatchByDirectIndex(const GroupedFeatures& query,
                                             const GroupedFeatures& keyframe,
                                             const MatchOptions& options) {
  const std::size_t keyframe_features =
      keyframe.group_count ? keyframe.group_begin[keyframe.group_count] : 0;
  OneToOne assigner(keyframe_features);
  std::uint32_t qi = 0, ki = 0;
  while (qi < query.group_count && ki < keyframe.group_count) {
    if (query.group_nodes[qi] < keyframe.group_nodes[ki]) {
      ++qi;
    } else if (keyframe.group_nodes[ki] < query.group_nodes[qi]) {
      ++ki;
    } else {
      const std::uint32_t kb = keyframe.group_begin[ki], ke = keyframe.group_begin[ki + 1];
      for (std::uint32_t p = query.group_begin[qi]; p < query.group_begin[qi + 1]; ++p) {
        const std::uint32_t q = query.order ? query.order[p] : p;
        const BestTwo found = SearchRange(query.descriptors[q], keyframe.descriptors, kb, ke);
        if (!Passes(found, options)) continue;
        assigner.Offer(q, found.best_index, found.best);
      }
      ++qi;
      ++ki;
    }
  }
  std::vector<FeatureMatch> matches =
      OrientationConsistent(assigner.Take(), query.keypoints, keyframe.keypoints, options);
  SortByQuery(&matches);
  return matches;
}

std::vector<FeatureMatch> MatchExhaustive(const OrbFeatures& query, const OrbFeatures& keyframe,
                                          const MatchOptions& options) {
  OneToOne assigner(keyframe.descriptors.size());
  const auto count = static_cast<std::uint32_t>(keyframe.descriptors.size());
  for (std::uint32_t q = 0; q < query.descriptors.size(); ++q) {
    const BestTwo found = SearchRange(query.descriptors[q], keyframe.descriptors.data(), 0, count);
    if (Passes(found, options)) assigner.Offer(q, found.best_index, found.best);
  }
  std::vector<FeatureMatch> matches = OrientationConsistent(
      assigner.Take(), query.keypoints.data(), keyframe.keypoints.data(), options);
  SortByQuery(&matches);
  return matches;
}

}  // namespace vireloc::internal
