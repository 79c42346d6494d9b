// Relocalization from point features (the paper's point-feature version): a query
// frame -> ORB -> BoW -> candidate keyframes from the map's inverted index
// (shared-word filter, L1 score) -> ORB matching against each candidate through the
// direct index (Hamming threshold, ratio test, orientation consistency) -> the
// candidates sorted by their number of matched features. Each guess carries the
// keyframe's recorded X_WB and its feature matches; this class never estimates a pose
// itself (the Relocalizer solves metric poses from the matches: relocalizer.hpp,
// MetricPointOptions).
//
// Thread-safety: Relocalize* are const and may run concurrently from many threads,
// also while the map is being extended (AddFrame) — each call reads the map under
// its shared lock and sees the keyframes present when it started.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/orb_features.hpp"
#include "vireloc/status.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc {

struct PointRelocalizerOptions {
  // ORB of the query frame; Create copies the map's options over this unless
  // use_map_orb_options is false.
  OrbOptions orb;
  bool use_map_orb_options = true;
  int min_features = 50;                // fewer query features: kTooFewFeatures
  // Candidates share >= this x the best sharer's words (ORB-SLAM uses 0.8; lower here
  // because a keyframe with fewer features shares fewer words yet may match best).
  double min_shared_word_ratio = 0.5;
  double min_bow_score = 0.0;           // and score at least this
  int max_candidates = 20;              // best-scoring candidates that get ORB matching
  int max_hamming_distance = 50;        // bits, of 256
  double ratio = 0.75;                  // best < ratio x second best
  bool check_orientation = true;
  int min_matches = 20;                 // a candidate needs this many matched features
  int top_k = 5;                        // guesses returned, best first
};

// "relocalizer.top_k = 0: must be >= 1" style message, or Ok.
Status ValidatePointRelocalizerOptions(const PointRelocalizerOptions& options);

enum class PointRelocalizationStatus {
  kFound,           // at least one guess
  kTooFewFeatures,  // the query frame has fewer than min_features ORB features
  kNoCandidate,     // no keyframe passed the BoW stage (or the map is empty)
  kTooFewMatches,   // candidates existed but none reached min_matches
};
const char* ToString(PointRelocalizationStatus status);  // "found", "too_few_features", ...

// A query feature matched to a keyframe feature (indices into the query's features
// and the keyframe's stored ones, VisualMap::keyframe_features).
struct PointMatch {
  std::uint32_t query_feature = 0;
  std::uint32_t keyframe_feature = 0;
};

// One initial pose guess: a keyframe and the robot pose recorded with it.
struct PointGuess {
  std::uint32_t keyframe_id = 0;
  double timestamp_s = 0;
  int camera_id = 0;
  Pose X_WB = Pose::Identity();  // the primary SLAM's pose when the keyframe was taken
  int matches = 0;               // matched ORB features seen at the same octave (the ranking key)
  int all_matches = 0;           // every match, any octave (what min_matches gates on)
  double bow_score = 0;          // DBoW2 L1 score in [0, 1]
  int shared_words = 0;
  std::vector<PointMatch> feature_matches;  // all of them (all_matches)
};

struct PointRelocalization {
  PointRelocalizationStatus status = PointRelocalizationStatus::kNoCandidate;
  std::string reason;              // why, with the numbers seen (always filled)
  std::vector<PointGuess> guesses; // sorted by matches (then score); at most top_k
  int query_features = 0;
  int candidates_matched = 0;      // keyframes that went through ORB matching
  int best_matches = 0;            // over all matched candidates, accepted or not
  double best_bow_score = 0;
  double extract_ms = 0, bow_ms = 0, query_ms = 0, match_ms = 0;  // stage timing
};

class PointRelocalizer {
 public:
  // The map must outlive nothing: the relocalizer shares ownership.
  static Result<PointRelocalizer> Create(std::shared_ptr<const VisualMap> map,
                                         const PointRelocalizerOptions& options = {});

  // Whole query from an image. Errors only on bad input (empty or malformed view).
  // An image that finds nothing is a result with status != kFound and a reason.
  Result<PointRelocalization> Relocalize(const ImageView& image) const;
  // The same from features extracted elsewhere (extract_ms = 0).
  Result<PointRelocalization> RelocalizeFeatures(const OrbFeatures& features) const;
  // Baseline without the inverted index: matches the query against every keyframe
  // with the same matcher and ranks the same way. For benchmarks and tests.
  Result<PointRelocalization> RelocalizeBruteForce(const OrbFeatures& features) const;

  const PointRelocalizerOptions& options() const { return options_; }

 private:
  PointRelocalizer(std::shared_ptr<const VisualMap> map, const PointRelocalizerOptions& options)
      : map_(std::move(map)), options_(options) {}
  Result<PointRelocalization> Run(const OrbFeatures& features, bool brute_force) const;

  std::shared_ptr<const VisualMap> map_;
  PointRelocalizerOptions options_;
};

}  // namespace vireloc
