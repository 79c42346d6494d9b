#include "vireloc/visual_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>

#include "common/atomic_file.hpp"
#include "map/keyframe_policy.hpp"
#include "map/map_codec.hpp"
#include "map/visual_map_impl.hpp"
#include "points/guided_matcher.hpp"
#include "points/keypoint_checks.hpp"

namespace vireloc {
namespace {

constexpr const char* kMetaTag = "META";
constexpr const char* kKeyframesTag = "KFRM";
constexpr const char* kSessionsTag = "SESS";

bool IsRigid(const Pose& X) {
  return X.matrix().allFinite() &&
         (X.linear().transpose() * X.linear()).isApprox(Eigen::Matrix3d::Identity(), 1e-6);
}

std::vector<std::uint32_t> WordsOf(const BowVector& bow) {
  std::vector<std::uint32_t> words;
  words.reserve(bow.size());
  for (const BowEntry& e : bow) words.push_back(e.word);
  return words;
}

}  // namespace

Status ValidateMappingOptions(const MappingOptions& options) {
  if (Status s = ValidateOrbOptions(options.orb); !s.ok()) return Status::Error("mapping." + s.message());
  const KeyframePolicy& p = options.policy;
  if (!(p.min_translation_m >= 0) || !std::isfinite(p.min_translation_m)) {
    return Status::Error("mapping.policy.min_translation_m = " + std::to_string(p.min_translation_m) +
                         ": must be finite and >= 0");
  }
  if (!(p.min_rotation_deg >= 0) || !std::isfinite(p.min_rotation_deg)) {
    return Status::Error("mapping.policy.min_rotation_deg = " + std::to_string(p.min_rotation_deg) +
                         ": must be finite and >= 0");
  }
  if (!(p.min_new_word_fraction > 0 && p.min_new_word_fraction <= 1)) {
    return Status::Error("mapping.policy.min_new_word_fraction = " +
                         std::to_string(p.min_new_word_fraction) + ": must be in (0, 1]");
  }
  if (p.min_features < 1) {
    return Status::Error("mapping.policy.min_features = " + std::to_string(p.min_features) +
                         ": must be >= 1");
  }
  if (!(options.revisit.min_match_share > 0 && options.revisit.min_match_share <= 1)) {
    return Status::Error("mapping.revisit.min_match_share = " +
                         std::to_string(options.revisit.min_match_share) + ": must be in (0, 1]");
  }
  if (options.revisit.max_sessions_per_place < 1) {
    return Status::Error("mapping.revisit.max_sessions_per_place = " +
                         std::to_string(options.revisit.max_sessions_per_place) + ": must be >= 1");
  }
  if (options.direct_index_levels_up < 0 || options.direct_index_levels_up > 8) {
    return Status::Error("mapping.direct_index_levels_up = " +
                         std::to_string(options.direct_index_levels_up) + ": must be in [0, 8]");
  }
  return Status::Ok();
}

VisualMap::VisualMap(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VisualMap::VisualMap(VisualMap&&) noexcept = default;
VisualMap& VisualMap::operator=(VisualMap&&) noexcept = default;
VisualMap::~VisualMap() = default;

Result<VisualMap> VisualMap::Create(std::shared_ptr<const Vocabulary> vocabulary,
                                    const MappingOptions& options) {
  if (!vocabulary) return Status::Error("visual map: no vocabulary given");
  if (Status s = ValidateMappingOptions(options); !s.ok()) return s;
  auto impl = std::make_unique<Impl>(std::move(vocabulary), options);
  impl->created_empty = true;
  return VisualMap(std::move(impl));
}

Result<VisualMap> VisualMap::Load(const std::string& path,
                                  std::shared_ptr<const Vocabulary> vocabulary) {
  Result<std::vector<std::uint8_t>> bytes = internal::ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  return FromBytes(*bytes, std::move(vocabulary), path);
}

Result<VisualMap> VisualMap::FromBytes(const std::vector<std::uint8_t>& bytes,
                                       std::shared_ptr<const Vocabulary> vocabulary,
                                       const std::string& what) {
  if (!vocabulary) return Status::Error(what + ": no vocabulary given");
  auto sections = internal::ReadSections(bytes, kFormatVersion, what);
  if (!sections.ok()) return sections.status();
  const internal::SectionView* meta = nullptr;
  const internal::SectionView* keyframes = nullptr;
  const internal::SectionView* sessions = nullptr;
  for (const auto& section : *sections) {
    if (section.tag == kMetaTag) meta = &section;
    if (section.tag == kKeyframesTag) keyframes = &section;
    if (section.tag == kSessionsTag) sessions = &section;
  }
  if (!meta || !keyframes) {
    return Status::Error(what + ": missing section '" + (meta ? kKeyframesTag : kMetaTag) + "'");
  }
  MappingOptions options;
  std::uint32_t keyframe_count = 0;
  if (Status s = internal::DecodeMeta(*meta, *vocabulary, what, &options, &keyframe_count);
      !s.ok()) {
    return s;
  }
  auto impl = std::make_unique<Impl>(vocabulary, options);
  if (Status s = internal::DecodeKeyframes(*keyframes, *vocabulary, keyframe_count, what,
                                           &impl->database);
      !s.ok()) {
    return s;
  }
  impl->database.ShrinkToFit();
  if (sessions) {
    if (Status s = internal::DecodeSessions(*sessions, keyframe_count, what, &impl->session_count,
                                            &impl->keyframe_sessions);
        !s.ok()) {
      return s;
    }
  } else {
    impl->keyframe_sessions.assign(keyframe_count, 0);  // a map from before sessions
  }
  for (const auto& section : *sections) {
    if (&section == meta || &section == keyframes || &section == sessions) continue;
    impl->extra_sections[section.tag].assign(section.data, section.data + section.size);
  }
  return VisualMap(std::move(impl));
}

std::vector<std::uint8_t> VisualMap::ToBytes() const {
  std::shared_lock lock(impl_->mutex);
  std::vector<internal::SectionBytes> sections;
  sections.push_back({kMetaTag, internal::EncodeMeta(*impl_->vocabulary, impl_->options,
                                                     static_cast<std::uint32_t>(impl_->database.size()))});
  sections.push_back({kKeyframesTag, internal::EncodeKeyframes(impl_->database)});
  sections.push_back(
      {kSessionsTag, internal::EncodeSessions(impl_->session_count, impl_->keyframe_sessions)});
  for (const auto& [tag, bytes] : impl_->extra_sections) sections.push_back({tag, bytes});
  return internal::WriteSections(kFormatVersion, sections);
}

Status VisualMap::Save(const std::string& path) const {
  return internal::WriteFileAtomically(path, ToBytes());
}

Result<FrameResult> VisualMap::AddFrame(const CameraFrame& frame) {
  if (!IsRigid(frame.X_WB) || !IsRigid(frame.X_BC) || !std::isfinite(frame.timestamp_s)) {
    return Status::Error("frame at t = " + std::to_string(frame.timestamp_s) +
                         ": X_WB, X_BC and timestamp must be finite rigid transforms / numbers");
  }
  // The expensive part runs without the lock.
  Result<OrbFeatures> features = ExtractOrbFeatures(frame.image, impl_->options.orb);
  if (!features.ok()) return Status::Error("frame at t = " + std::to_string(frame.timestamp_s) +
                                           ": " + features.message());
  FrameResult result;
  result.feature_count = static_cast<int>(features->descriptors.size());
  if (result.feature_count < impl_->options.policy.min_features) {
    result.decision = FrameDecision::kSkippedTooFewFeatures;
    result.reason = std::to_string(result.feature_count) + " features < policy.min_features " +
                    std::to_string(impl_->options.policy.min_features);
    return result;
  }
  BowVector bow;
  FeatureGroups groups;
  impl_->vocabulary->Transform(features->descriptors, &bow, &groups,
                               impl_->options.direct_index_levels_up);
  std::vector<std::uint32_t> words = WordsOf(bow);
  const Pose X_WC = frame.X_WB * frame.X_BC;

  std::unique_lock lock(impl_->mutex);
  auto last = impl_->last_by_camera.find(frame.camera_id);
  const bool first = last == impl_->last_by_camera.end();
  result.new_word_fraction = first ? 1.0 : internal::NewWordFraction(words, last->second.words);
  const internal::PolicyDecision decision = internal::DecideKeyframe(
      impl_->options.policy, first ? nullptr : &last->second.X_WC, X_WC, result.new_word_fraction);
  result.reason = decision.reason;
  if (!decision.keep) {
    result.decision = FrameDecision::kSkippedTooClose;
    return result;
  }
  internal::StoredKeyframe keyframe = internal::MakeStoredKeyframe(*features, groups);
  keyframe.timestamp_s = frame.timestamp_s;
  keyframe.camera_id = frame.camera_id;
  keyframe.X_WB = frame.X_WB;
  keyframe.X_BC = frame.X_BC;
  if (const auto known = impl_->FindKnownView(keyframe, X_WC)) {
    result.decision = FrameDecision::kSkippedKnownView;
    result.reason = *known;
    // The policy goes on from this view, as if it had been kept: the map holds it.
    impl_->last_by_camera[frame.camera_id] = {X_WC, std::move(words)};
    return result;
  }
  result.keyframe_id = impl_->AddToDatabase(std::move(keyframe), bow);
  result.decision = FrameDecision::kKeyframeAdded;
  impl_->last_by_camera[frame.camera_id] = {X_WC, std::move(words)};
  return result;
}

Result<std::uint32_t> VisualMap::AddKeyframe(double timestamp_s, int camera_id, const Pose& X_WB,
                                             const Pose& X_BC, const OrbFeatures& features) {
  if (!IsRigid(X_WB) || !IsRigid(X_BC) || !std::isfinite(timestamp_s)) {
    return Status::Error("keyframe at t = " + std::to_string(timestamp_s) +
                         ": X_WB, X_BC and timestamp must be finite");
  }
  if (features.keypoints.size() != features.descriptors.size()) {
    return Status::Error("keyframe: " + std::to_string(features.keypoints.size()) +
                         " keypoints but " + std::to_string(features.descriptors.size()) +
                         " descriptors: must be equal");
  }
  if (static_cast<int>(features.descriptors.size()) < impl_->options.policy.min_features) {
    return Status::Error("keyframe: " + std::to_string(features.descriptors.size()) +
                         " features < policy.min_features " +
                         std::to_string(impl_->options.policy.min_features));
  }
  for (std::size_t i = 0; i < features.keypoints.size(); ++i) {
    const std::string bad = internal::InvalidKeypoint(features.keypoints[i]);
    if (!bad.empty()) return Status::Error("keyframe: keypoint " + std::to_string(i) + ": " + bad);
  }
  BowVector bow;
  FeatureGroups groups;
  impl_->vocabulary->Transform(features.descriptors, &bow, &groups,
                               impl_->options.direct_index_levels_up);
  internal::StoredKeyframe keyframe = internal::MakeStoredKeyframe(features, groups);
  keyframe.timestamp_s = timestamp_s;
  keyframe.camera_id = camera_id;
  keyframe.X_WB = X_WB;
  keyframe.X_BC = X_BC;
  std::unique_lock lock(impl_->mutex);
  const std::uint32_t id = impl_->AddToDatabase(std::move(keyframe), bow);
  impl_->last_by_camera[camera_id] = {X_WB * X_BC, WordsOf(bow)};
  return id;
}

std::uint32_t VisualMap::Impl::AddToDatabase(internal::StoredKeyframe keyframe,
                                             const BowVector& bow) {
  keyframe_sessions.push_back(session_count - 1);
  created_empty = false;
  return database.Add(std::move(keyframe), bow);
}

std::optional<std::string> VisualMap::Impl::FindKnownView(const internal::StoredKeyframe& frame,
                                                          const Pose& X_WC) const {
  const RevisitPolicy& revisit = options.revisit;
  const KeyframePolicy& policy = options.policy;
  if (!revisit.enabled || earlier_keyframes == 0) return std::nullopt;
  std::optional<std::string> best;
  double best_share = revisit.min_match_share;
  std::vector<std::uint32_t> sessions_here;  // sorted
  for (std::uint32_t id = 0; id < earlier_keyframes; ++id) {
    const internal::StoredKeyframe& k = database.keyframe(id);
    if (k.camera_id != frame.camera_id) continue;
    const Pose X_WK = k.X_WB * k.X_BC;
    const double moved_m = (X_WK.translation() - X_WC.translation()).norm();
    const double turned_deg = AngleBetween(X_WK, X_WC) * 180.0 / M_PI;
    if (moved_m > policy.min_translation_m || turned_deg > policy.min_rotation_deg) continue;
    const auto at =
        std::lower_bound(sessions_here.begin(), sessions_here.end(), keyframe_sessions[id]);
    if (at == sessions_here.end() || *at != keyframe_sessions[id])
      sessions_here.insert(at, keyframe_sessions[id]);
    const std::size_t matches =
        internal::MatchByDirectIndex(internal::GroupedView(frame), internal::GroupedView(k),
                                     internal::MatchOptions{})
            .size();
    const double share = double(matches) / double(frame.keypoints.size());
    if (share < best_share) continue;
    best_share = share;
    char text[200];
    std::snprintf(text, sizeof text,
                  "the map holds this view: keyframe %u of session %u, %.3f m and %.2f deg "
                  "away, %zu matches (%.2f of the features >= %.2f)",
                  id, keyframe_sessions[id], moved_m, turned_deg, matches, share,
                  revisit.min_match_share);
    best = text;
  }
  const int sessions = static_cast<int>(sessions_here.size());
  if (!best && sessions >= revisit.max_sessions_per_place) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "keyframes of %d sessions hold this place (max_sessions_per_place %d), none "
                  "matching %.2f of the features",
                  sessions, revisit.max_sessions_per_place, revisit.min_match_share);
    best = text;
  }
  return best;
}

std::uint32_t VisualMap::BeginSession() {
  std::unique_lock lock(impl_->mutex);
  const std::uint32_t earlier = static_cast<std::uint32_t>(impl_->database.size());
  // A map just created has no earlier session to revisit: it stays session 0.
  if (!(impl_->created_empty && earlier == 0)) {
    ++impl_->session_count;
    impl_->earlier_keyframes = earlier;
    impl_->last_by_camera.clear();
  }
  return impl_->session_count - 1;
}

std::uint32_t VisualMap::session_count() const {
  std::shared_lock lock(impl_->mutex);
  return impl_->session_count;
}

Status VisualMap::SetRevisitPolicy(const RevisitPolicy& revisit) {
  MappingOptions options = impl_->options;
  options.revisit = revisit;
  if (Status s = ValidateMappingOptions(options); !s.ok()) return s;
  std::unique_lock lock(impl_->mutex);
  impl_->options.revisit = revisit;
  return Status::Ok();
}

std::size_t VisualMap::keyframe_count() const {
  std::shared_lock lock(impl_->mutex);
  return impl_->database.size();
}

Result<KeyframeInfo> VisualMap::keyframe(std::uint32_t id) const {
  std::shared_lock lock(impl_->mutex);
  if (id >= impl_->database.size()) {
    return Status::Error("keyframe id " + std::to_string(id) + ": map has " +
                         std::to_string(impl_->database.size()) + " keyframes");
  }
  const internal::StoredKeyframe& k = impl_->database.keyframe(id);
  return KeyframeInfo{id,
                      k.timestamp_s,
                      k.camera_id,
                      k.X_WB,
                      k.X_BC,
                      static_cast<int>(k.keypoints.size()),
                      static_cast<int>(k.word_count),
                      impl_->keyframe_sessions[id]};
}

Result<OrbFeatures> VisualMap::keyframe_features(std::uint32_t id) const {
  std::shared_lock lock(impl_->mutex);
  if (id >= impl_->database.size()) return Status::Error("keyframe id " + std::to_string(id) + ": no such keyframe");
  const internal::StoredKeyframe& k = impl_->database.keyframe(id);
  return OrbFeatures{k.keypoints, k.descriptors};
}

Result<BowVector> VisualMap::keyframe_bow(std::uint32_t id) const {
  std::shared_lock lock(impl_->mutex);
  if (id >= impl_->database.size()) return Status::Error("keyframe id " + std::to_string(id) + ": no such keyframe");
  return impl_->database.BowOf(id);
}

const MappingOptions& VisualMap::options() const { return impl_->options; }
const Vocabulary& VisualMap::vocabulary() const { return *impl_->vocabulary; }
std::shared_ptr<const Vocabulary> VisualMap::shared_vocabulary() const { return impl_->vocabulary; }

std::size_t VisualMap::MemoryBytes() const {
  std::shared_lock lock(impl_->mutex);
  return impl_->database.MemoryBytes();
}

Status VisualMap::SetSection(const std::string& tag, std::vector<std::uint8_t> bytes) {
  if (Status s = internal::ValidateSectionTag(tag); !s.ok()) return s;
  if (tag == kMetaTag || tag == kKeyframesTag || tag == kSessionsTag) {
    return Status::Error("section tag '" + tag + "': reserved for the visual map itself");
  }
  std::unique_lock lock(impl_->mutex);
  impl_->extra_sections[tag] = std::move(bytes);
  return Status::Ok();
}

std::optional<std::vector<std::uint8_t>> VisualMap::Section(const std::string& tag) const {
  std::shared_lock lock(impl_->mutex);
  auto it = impl_->extra_sections.find(tag);
  if (it == impl_->extra_sections.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> VisualMap::SectionTags() const {
  std::shared_lock lock(impl_->mutex);
  std::vector<std::string> tags;
  for (const auto& [tag, bytes] : impl_->extra_sections) tags.push_back(tag);
  return tags;
}

}  // namespace vireloc
