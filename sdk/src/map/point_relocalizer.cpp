#include "vireloc/point_relocalizer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>

#include "common/stopwatch.hpp"
#include "map/visual_map_impl.hpp"
#include "points/guided_matcher.hpp"

namespace vireloc {
namespace {

using internal::Clock;
using internal::MsSince;

std::string Format(const char* format, double a, double b = 0, double c = 0) {
  char text[256];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

}  // namespace

const char* ToString(PointRelocalizationStatus status) {
  switch (status) {
    case PointRelocalizationStatus::kFound: return "found";
    case PointRelocalizationStatus::kTooFewFeatures: return "too_few_features";
    case PointRelocalizationStatus::kNoCandidate: return "no_candidate";
    case PointRelocalizationStatus::kTooFewMatches: return "too_few_matches";
  }
  return "unknown";
}

Status ValidatePointRelocalizerOptions(const PointRelocalizerOptions& o) {
  if (Status s = ValidateOrbOptions(o.orb); !s.ok()) return Status::Error("relocalizer." + s.message());
  auto bad = [](const std::string& field, double value, const char* rule) {
    return Status::Error("relocalizer." + field + " = " + std::to_string(value) + ": " + rule);
  };
  if (o.min_features < 1) return bad("min_features", o.min_features, "must be >= 1");
  if (!(o.min_shared_word_ratio >= 0 && o.min_shared_word_ratio <= 1)) {
    return bad("min_shared_word_ratio", o.min_shared_word_ratio, "must be in [0, 1]");
  }
  if (!(o.min_bow_score >= 0 && o.min_bow_score <= 1)) return bad("min_bow_score", o.min_bow_score, "must be in [0, 1]");
  if (o.max_candidates < 1) return bad("max_candidates", o.max_candidates, "must be >= 1");
  if (o.max_hamming_distance < 0 || o.max_hamming_distance > 256) {
    return bad("max_hamming_distance", o.max_hamming_distance, "must be in [0, 256]");
  }
  if (!(o.ratio > 0 && o.ratio <= 1)) return bad("ratio", o.ratio, "must be in (0, 1]");
  if (o.min_matches < 1) return bad("min_matches", o.min_matches, "must be >= 1");
  if (o.top_k < 1) return bad("top_k", o.top_k, "must be >= 1");
  return Status::Ok();
}

Result<PointRelocalizer> PointRelocalizer::Create(std::shared_ptr<const VisualMap> map,
                                                  const PointRelocalizerOptions& options) {
  if (!map) return Status::Error("point relocalizer: no map given");
  PointRelocalizerOptions effective = options;
  if (effective.use_map_orb_options) effective.orb = map->options().orb;
  if (Status s = ValidatePointRelocalizerOptions(effective); !s.ok()) return s;
  return PointRelocalizer(std::move(map), effective);
}

Result<PointRelocalization> PointRelocalizer::Relocalize(const ImageView& image) const {
  const auto start = Clock::now();
  Result<OrbFeatures> features = ExtractOrbFeatures(image, options_.orb);
  if (!features.ok()) return Status::Error("relocalize: " + features.message());
  const double extract_ms = MsSince(start);
  Result<PointRelocalization> result = Run(*features, false);
  if (result.ok()) result->extract_ms = extract_ms;
  return result;
}

Result<PointRelocalization> PointRelocalizer::RelocalizeFeatures(const OrbFeatures& features) const {
  return Run(features, false);
}

Result<PointRelocalization> PointRelocalizer::RelocalizeBruteForce(const OrbFeatures& features) const {
  return Run(features, true);
}

Result<PointRelocalization> PointRelocalizer::Run(const OrbFeatures& features,
                                                  bool brute_force) const {
  if (features.keypoints.size() != features.descriptors.size()) {
    return Status::Error("relocalize: keypoint and descriptor counts differ");
  }
  PointRelocalization out;
  out.query_features = static_cast<int>(features.descriptors.size());
  if (out.query_features < options_.min_features) {
    out.status = PointRelocalizationStatus::kTooFewFeatures;
    out.reason = Format("query frame has %.0f ORB features < min_features %.0f",
                        out.query_features, options_.min_features);
    return out;
  }
  const VisualMap::Impl& map = *map_->impl_;
  auto start = Clock::now();
  BowVector bow;
  FeatureGroups groups;
  map.vocabulary->Transform(features.descriptors, &bow, &groups,
                            map.options.direct_index_levels_up);
  out.bow_ms = MsSince(start);

  std::shared_lock lock(map.mutex);
  start = Clock::now();
  std::vector<internal::QueryCandidate> candidates;
  if (brute_force) {
    for (std::uint32_t k = 0; k < map.database.size(); ++k) candidates.push_back({k, 0.0f, 0});
  } else {
    internal::QueryOptions query{options_.min_shared_word_ratio, options_.min_bow_score,
                                 options_.max_candidates};
    internal::QueryStats stats;
    candidates = map.database.Query(bow, query, &stats);
    out.best_bow_score = stats.best_score;
    if (candidates.empty()) {
      out.status = PointRelocalizationStatus::kNoCandidate;
      out.reason = map.database.size() == 0
                       ? std::string("the map has no keyframes")
                       : Format("no keyframe passed the BoW stage: %.0f keyframes share words "
                                "(at most %.0f), best score %.3f",
                                stats.keyframes_sharing_words, stats.max_shared_words,
                                stats.best_score);
      return out;
    }
  }
  out.query_ms = MsSince(start);

  start = Clock::now();
  internal::GroupedFeatures query;
  query.keypoints = features.keypoints.data();
  query.descriptors = features.descriptors.data();
  query.group_nodes = groups.node_ids.data();
  query.group_begin = groups.group_begin.data();
  query.group_count = static_cast<std::uint32_t>(groups.node_ids.size());
  query.order = groups.features.data();
  const internal::MatchOptions match{options_.max_hamming_distance, options_.ratio,
                                     options_.check_orientation, 30};
  std::vector<PointGuess> accepted;
  for (const internal::QueryCandidate& candidate : candidates) {
    const internal::StoredKeyframe& k = map.database.keyframe(candidate.keyframe);
    // The ranking counts only matches seen at the same pyramid octave: a feature
    // matched across octaves was seen from a different distance, i.e. the keyframe
    // stood nearer or farther along the view direction (what separates neighbours down
    // a corridor). Whether the place is recognized at all is decided on every match:
    // a robot put down elsewhere sees the place from other distances, and gating on
    // same-octave matches rejected true places (the garage kidnaps).
    const std::vector<internal::FeatureMatch> found =
        internal::MatchByDirectIndex(query, internal::GroupedView(k), match);
    int matches = 0;
    for (const internal::FeatureMatch& m : found) {
      matches += features.keypoints[m.query].octave == k.keypoints[m.keyframe].octave;
    }
    const int all_matches = static_cast<int>(found.size());
    ++out.candidates_matched;
    out.best_matches = std::max(out.best_matches, all_matches);
    if (all_matches < options_.min_matches) continue;
    PointGuess guess{candidate.keyframe,
                     k.timestamp_s,
                     k.camera_id,
                     k.X_WB,
                     matches,
                     all_matches,
                     candidate.score,
                     static_cast<int>(candidate.shared_words),
                     {}};
    guess.feature_matches.reserve(found.size());
    for (const internal::FeatureMatch& m : found)
      guess.feature_matches.push_back({m.query, m.keyframe});
    accepted.push_back(std::move(guess));
  }
  out.match_ms = MsSince(start);
  std::sort(accepted.begin(), accepted.end(), [](const PointGuess& a, const PointGuess& b) {
    if (a.matches != b.matches) return a.matches > b.matches;
    if (a.all_matches != b.all_matches) return a.all_matches > b.all_matches;
    if (a.bow_score != b.bow_score) return a.bow_score > b.bow_score;
    return a.keyframe_id < b.keyframe_id;
  });
  if (accepted.size() > static_cast<std::size_t>(options_.top_k)) accepted.resize(options_.top_k);
  out.guesses = std::move(accepted);
  if (out.guesses.empty()) {
    out.status = PointRelocalizationStatus::kTooFewMatches;
    out.reason = Format("%.0f candidates matched, best has %.0f ORB matches < min_matches %.0f",
                        out.candidates_matched, out.best_matches, options_.min_matches);
  } else {
    out.status = PointRelocalizationStatus::kFound;
    out.reason = Format("%.0f guesses; best keyframe has %.0f matches, BoW score %.3f",
                        double(out.guesses.size()), out.guesses[0].matches,
                        out.guesses[0].bow_score);
  }
  return out;
}

}  // namespace vireloc
