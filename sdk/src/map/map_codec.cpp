#include "map/map_codec.hpp"

#include <cmath>

#include "common/binary_io.hpp"
#include "points/keypoint_checks.hpp"

namespace vireloc::internal {
namespace {

constexpr std::uint32_t kMaxFeaturesPerKeyframe = 1u << 20;

void PutPose(ByteWriter* w, const Pose& X) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) w->Put(X.matrix()(r, c));
  }
}

Status GetPose(ByteReader* r, Pose* X, const std::string& where) {
  Eigen::Matrix<double, 3, 4> m;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      if (Status s = r->Get(&m(row, col)); !s.ok()) return s;
    }
  }
  const Eigen::Matrix3d R = m.leftCols<3>();
  if (!m.allFinite() || !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) {
    return Status::Error(where + ": not a finite rigid transform");
  }
  *X = Pose::Identity();
  X->linear() = R;
  X->translation() = m.col(3);
  return Status::Ok();
}

Status Check(bool ok, const std::string& message) {
  return ok ? Status::Ok() : Status::Error(message);
}

Status DecodeOne(ByteReader* r, const Vocabulary& vocabulary, std::uint32_t index,
                 const std::string& what, KeyframeDatabase* database) {
  const std::string where = what + ": keyframe " + std::to_string(index);
  StoredKeyframe k;
  std::uint32_t id = 0, feature_count = 0, group_count = 0, bow_count = 0;
  if (Status s = r->Get(&id); !s.ok()) return s;
  if (id != index) return Status::Error(where + ": id " + std::to_string(id) + " out of order");
  for (Status s : {r->Get(&k.timestamp_s), r->Get(&k.camera_id)}) {
    if (!s.ok()) return s;
  }
  if (Status s = GetPose(r, &k.X_WB, where + ": X_WB"); !s.ok()) return s;
  if (Status s = GetPose(r, &k.X_BC, where + ": X_BC"); !s.ok()) return s;
  if (Status s = r->Get(&feature_count); !s.ok()) return s;
  if (Status s = Check(feature_count <= kMaxFeaturesPerKeyframe && std::isfinite(k.timestamp_s),
                       where + ": feature_count " + std::to_string(feature_count) +
                           " or timestamp out of range");
      !s.ok()) {
    return s;
  }
  // Sizes are checked against the remaining bytes before allocating.
  if (feature_count * (sizeof(Keypoint) + sizeof(OrbDescriptor)) > r->remaining()) {
    return Status::Error(where + ": truncated feature arrays");
  }
  k.keypoints.resize(feature_count);
  k.descriptors.resize(feature_count);
  for (Status s : {r->GetArray(k.keypoints.data(), feature_count),
                   r->GetArray(k.descriptors.data(), feature_count), r->Get(&group_count)}) {
    if (!s.ok()) return s;
  }
  for (std::uint32_t i = 0; i < feature_count; ++i) {
    const std::string bad = InvalidKeypoint(k.keypoints[i]);
    if (!bad.empty()) return Status::Error(where + ": keypoint " + std::to_string(i) + ": " + bad);
  }
  if (group_count > feature_count + 1 || group_count * 8ull > r->remaining()) {
    return Status::Error(where + ": group_count " + std::to_string(group_count) + " out of range");
  }
  k.group_nodes.resize(group_count);
  k.group_begin.resize(group_count + 1);
  for (Status s : {r->GetArray(k.group_nodes.data(), group_count),
                   r->GetArray(k.group_begin.data(), group_count + 1), r->Get(&bow_count)}) {
    if (!s.ok()) return s;
  }
  bool groups_ok = k.group_begin.front() == 0 && k.group_begin.back() == feature_count;
  for (std::uint32_t g = 0; g < group_count && groups_ok; ++g) {
    groups_ok = k.group_nodes[g] < vocabulary.node_count() &&
                k.group_begin[g] <= k.group_begin[g + 1] &&
                (g == 0 || k.group_nodes[g - 1] < k.group_nodes[g]);
  }
  if (!groups_ok) return Status::Error(where + ": inconsistent direct index (corrupted file)");
  if (bow_count > vocabulary.word_count() || bow_count * 8ull > r->remaining()) {
    return Status::Error(where + ": bow_count " + std::to_string(bow_count) + " out of range");
  }
  BowVector bow(bow_count);
  for (BowEntry& e : bow) {
    for (Status s : {r->Get(&e.word), r->Get(&e.weight)}) {
      if (!s.ok()) return s;
    }
  }
  for (std::size_t i = 0; i < bow.size(); ++i) {
    if (bow[i].word >= vocabulary.word_count() || !std::isfinite(bow[i].weight) ||
        bow[i].weight < 0 || (i > 0 && bow[i - 1].word >= bow[i].word)) {
      return Status::Error(where + ": BoW entry " + std::to_string(i) +
                           " has a bad word or weight (corrupted file)");
    }
  }
  database->Add(std::move(k), bow);
  return Status::Ok();
}

}  // namespace

std::vector<std::uint8_t> EncodeMeta(const Vocabulary& vocabulary, const MappingOptions& options,
                                     std::uint32_t keyframe_count) {
  ByteWriter w;
  w.Put(vocabulary.checksum());
  w.Put(vocabulary.word_count());
  w.Put(vocabulary.node_count());
  w.Put(static_cast<std::int32_t>(options.direct_index_levels_up));
  w.Put(static_cast<std::int32_t>(options.orb.feature_count));
  w.Put(options.orb.scale_factor);
  w.Put(static_cast<std::int32_t>(options.orb.pyramid_levels));
  w.Put(static_cast<std::int32_t>(options.orb.fast_threshold));
  w.Put(static_cast<std::int32_t>(options.orb.edge_threshold_px));
  w.Put(options.policy.min_translation_m);
  w.Put(options.policy.min_rotation_deg);
  w.Put(options.policy.min_new_word_fraction);
  w.Put(static_cast<std::int32_t>(options.policy.min_features));
  w.Put(keyframe_count);
  return std::move(w.bytes());
}

Status DecodeMeta(const SectionView& section, const Vocabulary& vocabulary,
                  const std::string& what, MappingOptions* options,
                  std::uint32_t* keyframe_count) {
  ByteReader r(section.data, section.size, what + ": section META");
  std::uint32_t checksum = 0, words = 0, nodes = 0;
  std::int32_t levels_up = 0, features = 0, pyramid = 0, fast = 0, edge = 0, min_features = 0;
  for (Status s : {r.Get(&checksum), r.Get(&words), r.Get(&nodes), r.Get(&levels_up),
                   r.Get(&features), r.Get(&options->orb.scale_factor), r.Get(&pyramid),
                   r.Get(&fast), r.Get(&edge), r.Get(&options->policy.min_translation_m),
                   r.Get(&options->policy.min_rotation_deg),
                   r.Get(&options->policy.min_new_word_fraction), r.Get(&min_features),
                   r.Get(keyframe_count)}) {
    if (!s.ok()) return s;
  }
  if (checksum != vocabulary.checksum() || words != vocabulary.word_count() ||
      nodes != vocabulary.node_count()) {
    return Status::Error(what + ": built with another vocabulary (checksum " +
                         std::to_string(checksum) + ", " + std::to_string(words) +
                         " words) than the one given (checksum " +
                         std::to_string(vocabulary.checksum()) + ", " +
                         std::to_string(vocabulary.word_count()) + " words)");
  }
  options->direct_index_levels_up = levels_up;
  options->orb.feature_count = features;
  options->orb.pyramid_levels = pyramid;
  options->orb.fast_threshold = fast;
  options->orb.edge_threshold_px = edge;
  options->policy.min_features = min_features;
  if (Status s = ValidateMappingOptions(*options); !s.ok()) {
    return Status::Error(what + ": section META: " + s.message());
  }
  return Status::Ok();
}

std::vector<std::uint8_t> EncodeKeyframes(const KeyframeDatabase& database) {
  const std::vector<BowVector> bows = database.AllBowVectors();
  ByteWriter w;
  w.Put(static_cast<std::uint32_t>(database.size()));
  for (std::uint32_t i = 0; i < database.size(); ++i) {
    const StoredKeyframe& k = database.keyframe(i);
    w.Put(i);
    w.Put(k.timestamp_s);
    w.Put(k.camera_id);
    PutPose(&w, k.X_WB);
    PutPose(&w, k.X_BC);
    w.Put(static_cast<std::uint32_t>(k.keypoints.size()));
    w.PutArray(k.keypoints.data(), k.keypoints.size());
    w.PutArray(k.descriptors.data(), k.descriptors.size());
    w.Put(static_cast<std::uint32_t>(k.group_nodes.size()));
    w.PutArray(k.group_nodes.data(), k.group_nodes.size());
    w.PutArray(k.group_begin.data(), k.group_begin.size());
    w.Put(static_cast<std::uint32_t>(bows[i].size()));
    for (const BowEntry& e : bows[i]) {
      w.Put(e.word);
      w.Put(e.weight);
    }
  }
  return std::move(w.bytes());
}

Status DecodeKeyframes(const SectionView& section, const Vocabulary& vocabulary,
                       std::uint32_t keyframe_count, const std::string& what,
                       KeyframeDatabase* database) {
  ByteReader r(section.data, section.size, what + ": section KFRM");
  std::uint32_t count = 0;
  if (Status s = r.Get(&count); !s.ok()) return s;
  if (count != keyframe_count) {
    return Status::Error(what + ": section KFRM holds " + std::to_string(count) +
                         " keyframes, META says " + std::to_string(keyframe_count));
  }
  for (std::uint32_t i = 0; i < count; ++i) {
    if (Status s = DecodeOne(&r, vocabulary, i, what, database); !s.ok()) return s;
  }
  if (r.remaining() != 0) return Status::Error(what + ": section KFRM has trailing bytes");
  return Status::Ok();
}

std::vector<std::uint8_t> EncodeSessions(std::uint32_t session_count,
                                         const std::vector<std::uint32_t>& keyframe_sessions) {
  ByteWriter w;
  w.Put(session_count);
  w.Put(static_cast<std::uint32_t>(keyframe_sessions.size()));
  for (std::uint32_t session : keyframe_sessions) w.Put(session);
  return std::move(w.bytes());
}

Status DecodeSessions(const SectionView& section, std::uint32_t keyframe_count,
                      const std::string& what, std::uint32_t* session_count,
                      std::vector<std::uint32_t>* keyframe_sessions) {
  const std::string where = what + ": section SESS";
  ByteReader r(section.data, section.size, where);
  std::uint32_t count = 0;
  if (Status s = r.Get(session_count); !s.ok()) return s;
  if (Status s = r.Get(&count); !s.ok()) return s;
  if (*session_count == 0) return Status::Error(where + ": session count 0: must be >= 1");
  if (count != keyframe_count) {
    return Status::Error(where + ": " + std::to_string(count) + " keyframe sessions for " +
                         std::to_string(keyframe_count) + " keyframes");
  }
  keyframe_sessions->assign(count, 0);
  if (Status s = r.GetArray(keyframe_sessions->data(), count); !s.ok()) return s;
  if (r.remaining() != 0) {
    return Status::Error(where + ": " + std::to_string(r.remaining()) + " bytes after the end");
  }
  std::uint32_t previous = 0;
  for (std::uint32_t id = 0; id < count; ++id) {
    const std::uint32_t session = (*keyframe_sessions)[id];
    if (session >= *session_count || session < previous) {
      return Status::Error(where + ": keyframe " + std::to_string(id) + " in session " +
                           std::to_string(session) + ": must be in [" + std::to_string(previous) +
                           ", " + std::to_string(*session_count) + ")");
    }
    previous = session;
  }
  return Status::Ok();
}

}  // namespace vireloc::internal
