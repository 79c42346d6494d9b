// The keyframe map of the point-feature relocalizer. While mapping, every camera
// frame (image, timestamp, camera id, the primary SLAM's X_WB, the camera's X_BC)
// goes through ORB and the vocabulary; a keyframe policy keeps some of them with
// their keypoints, descriptors, BoW vector, direct index and X_WB, indexed by an
// inverted index over words. Several cameras share one map (camera id per
// keyframe). The map file is built from tagged, checksummed sections so other
// components (the object map) add their own. Relocalizing is point_relocalizer.hpp.
//
// Lifecycle: Create (new map) or Load (existing map, to relocalize or to keep
// mapping: ids continue) -> AddFrame ... -> Save.
//
// Sessions: every keyframe carries the id of the mapping session that added it (0 for
// the first); Save keeps them and the session count. To keep mapping a loaded map,
// BeginSession() first: keyframes added from then on belong to the new session, and a
// frame the map already holds (RevisitPolicy) is not added again, so a map does not
// grow on every pass through an unchanged place.
//
// Thread-safety: all const methods may run concurrently with each other and with
// AddFrame / AddKeyframe / SetSection (an internal reader-writer lock; the slow ORB
// extraction of AddFrame runs outside it). A PointRelocalizer may therefore query the
// map while an incremental mapper adds keyframes. Moving or destroying a map while
// it is in use is not allowed.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/orb_features.hpp"
#include "vireloc/status.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc {

// When a frame becomes a keyframe: the first frame of each camera, then whenever the
// camera moved or turned enough since that camera's last keyframe, or sees enough
// words the last keyframe did not have. Frames with too few features are never kept
// (a near-empty BoW vector scores high against every other empty one).
struct KeyframePolicy {
  double min_translation_m = 0.25;     // >= 0
  double min_rotation_deg = 10.0;      // >= 0
  // Share of the frame's words absent from the last keyframe, in (0, 1]. Only ~45-55%
  // of words repeat between overlapping views (descriptor noise moves features to
  // neighbouring leaves), so this fires only on a largely new view.
  double min_new_word_fraction = 0.8;
  int min_features = 100;              // >= 1
};

// When a frame of a later session shows what an earlier session's keyframe already
// holds. That keyframe must be of the same camera and within the keyframe policy's
// own spacing (min_translation_m, min_rotation_deg: the frame is as close to it as to
// a last keyframe the policy would skip), and at least min_match_share of the frame's
// ORB features must match it (the point relocalizer's matching: direct index, Hamming
// and ratio tests, one rotation). A view that matches less says the place looks
// different (another light, moved things, a repainted wall), and the frame becomes a
// keyframe of the new session beside the old. Not stored in the map file: a property
// of how the map is grown, not of the map. The default asks for five times the point
// relocalizer's min_matches (20) out of ~1000 features: a view the relocalizer would
// match with a wide margin. On photographs (tests/sdk/relocalization), a second pass
// 0.12-0.18 m beside the first, re-lit with noise, matched 0.11-0.63 of its features
// (median 0.31); the same poses before other photographs at most 0.01.
// A place that never matches (a plain wall, whose features are the sensor's noise)
// would get a keyframe on every pass: once keyframes of max_sessions_per_place earlier
// sessions stand within the spacing (say its day, dusk and night looks), no more are
// added there, so a map stops growing where it cannot improve. (Culling the least
// useful of them instead needs keyframe removal, which the map does not have yet.)
struct RevisitPolicy {
  bool enabled = true;
  double min_match_share = 0.1;    // in (0, 1]
  int max_sessions_per_place = 3;  // >= 1
};

struct MappingOptions {
  OrbOptions orb;
  KeyframePolicy policy;
  RevisitPolicy revisit;  // not stored (see above): after Load, as given to SetRevisitPolicy
  // Direct index level, counted up from the leaves (k=10, L=5: 3 -> 100 groups).
  int direct_index_levels_up = 3;
};

// "mapping.policy.min_features = 0: must be >= 1" style message, or Ok.
Status ValidateMappingOptions(const MappingOptions& options);

// One camera frame of the mapping session. X_WB comes from the primary SLAM; the
// image must stay alive during AddFrame.
struct CameraFrame {
  ImageView image;
  double timestamp_s = 0;
  int camera_id = 0;
  Pose X_WB = Pose::Identity();
  Pose X_BC = Pose::Identity();
};

enum class FrameDecision {
  kKeyframeAdded,
  kSkippedTooFewFeatures,
  kSkippedTooClose,
  kSkippedKnownView,  // an earlier session's keyframe holds this view (RevisitPolicy)
};

struct FrameResult {
  FrameDecision decision = FrameDecision::kSkippedTooClose;
  std::uint32_t keyframe_id = 0;  // valid when decision == kKeyframeAdded
  int feature_count = 0;
  double new_word_fraction = 0;   // against the camera's last keyframe (1 for the first)
  std::string reason;             // why, in words
};

// What a keyframe is, without its features.
struct KeyframeInfo {
  std::uint32_t id = 0;  // dense: 0, 1, 2 ... in insertion order, kept across Load
  double timestamp_s = 0;
  int camera_id = 0;
  Pose X_WB = Pose::Identity();
  Pose X_BC = Pose::Identity();
  int feature_count = 0;
  int word_count = 0;  // distinct words of its BoW vector
  std::uint32_t session = 0;  // the mapping session that added it, 0 the first
};

class VisualMap {
 public:
  // The map file format version Save writes and Load accepts.
  static constexpr std::uint32_t kFormatVersion = 1;

  static Result<VisualMap> Create(std::shared_ptr<const Vocabulary> vocabulary,
                                  const MappingOptions& options = {});
  // Reads a map written by Save. It must have been built with `vocabulary` (same
  // checksum); a missing, truncated, corrupted or wrong-version file, or another
  // vocabulary, is an error naming the file and the reason.
  static Result<VisualMap> Load(const std::string& path,
                                std::shared_ptr<const Vocabulary> vocabulary);
  static Result<VisualMap> FromBytes(const std::vector<std::uint8_t>& bytes,
                                     std::shared_ptr<const Vocabulary> vocabulary,
                                     const std::string& what = "visual map");

  // Writes the whole map atomically (temporary file + rename).
  Status Save(const std::string& path) const;
  std::vector<std::uint8_t> ToBytes() const;

  // Feeds one mapping frame: ORB, BoW, then the keyframe policy. Errors only on bad
  // input (empty image, non-finite pose); a skipped frame is a FrameResult.
  Result<FrameResult> AddFrame(const CameraFrame& frame);

  // Adds a keyframe from features extracted elsewhere, bypassing the policy (tests,
  // benchmarks, offline tools). Fails when it has fewer than policy.min_features
  // features or keypoints and descriptors differ in count. Returns its id.
  Result<std::uint32_t> AddKeyframe(double timestamp_s, int camera_id, const Pose& X_WB,
                                    const Pose& X_BC, const OrbFeatures& features);

  // Starts a new mapping session on this map (after Load, before its first frame):
  // later keyframes carry the returned id (the earlier session count), and the
  // RevisitPolicy skips frames the earlier sessions' keyframes already hold.
  std::uint32_t BeginSession();
  // Sessions that added to this map (1 for a new map; a map file from before sessions
  // were recorded reads as one session).
  std::uint32_t session_count() const;
  // Replaces the revisit policy (a Load gives the default). Errors on a bad value.
  Status SetRevisitPolicy(const RevisitPolicy& revisit);

  std::size_t keyframe_count() const;
  // Error when `id` >= keyframe_count().
  Result<KeyframeInfo> keyframe(std::uint32_t id) const;
  // The features of a keyframe, in stored order (grouped by direct-index node).
  Result<OrbFeatures> keyframe_features(std::uint32_t id) const;
  // Its BoW vector (rebuilt from the inverted index).
  Result<BowVector> keyframe_bow(std::uint32_t id) const;

  const MappingOptions& options() const;
  const Vocabulary& vocabulary() const;
  std::shared_ptr<const Vocabulary> shared_vocabulary() const;
  // Heap bytes held by keyframes and the inverted index (an estimate from sizes).
  std::size_t MemoryBytes() const;

  // Extra file sections owned by other components, stored and saved verbatim. `tag`
  // is 4 printable ASCII characters; "META", "KFRM" and "SESS" are the map's own. The object
  // map uses "OBJM". Setting a tag again replaces its bytes.
  Status SetSection(const std::string& tag, std::vector<std::uint8_t> bytes);
  std::optional<std::vector<std::uint8_t>> Section(const std::string& tag) const;
  std::vector<std::string> SectionTags() const;

  VisualMap(VisualMap&&) noexcept;
  VisualMap& operator=(VisualMap&&) noexcept;
  ~VisualMap();

 private:
  friend class PointRelocalizer;
  struct Impl;
  explicit VisualMap(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc
