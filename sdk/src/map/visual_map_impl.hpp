// VisualMap's private state, shared by the map's own files and PointRelocalizer.
#pragma once

#include <map>
#include <optional>
#include <shared_mutex>
#include <string>
#include <vector>

#include "map/keyframe_database.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc {

struct VisualMap::Impl {
  Impl(std::shared_ptr<const Vocabulary> vocabulary_in, const MappingOptions& options_in)
      : vocabulary(std::move(vocabulary_in)),
        options(options_in),
        database(vocabulary->word_count()) {}

  // The mapping policy's memory of each camera's last keyframe (not saved: after a
  // Load the next frame of each camera starts a keyframe).
  struct LastKeyframe {
    Pose X_WC = Pose::Identity();
    std::vector<std::uint32_t> words;  // sorted
  };

  std::shared_ptr<const Vocabulary> vocabulary;
  MappingOptions options;
  mutable std::shared_mutex mutex;  // readers: queries, getters, Save; writer: adds
  internal::KeyframeDatabase database;
  std::map<int, LastKeyframe> last_by_camera;
  // Sessions: the count, and per keyframe (by id) the session that added it. AddFrame
  // adds to the last, session_count - 1.
  std::uint32_t session_count = 1;
  std::vector<std::uint32_t> keyframe_sessions;
  // Keyframes with a smaller id are the earlier sessions' (set by BeginSession; 0 in a
  // map's first session): the revisit check looks at them.
  std::uint32_t earlier_keyframes = 0;
  bool created_empty = false;  // by Create, nothing added yet: BeginSession keeps session 0

  // The caller holds the lock (exclusive for AddToDatabase).
  std::uint32_t AddToDatabase(internal::StoredKeyframe keyframe, const BowVector& bow);
  // Why the map already holds this view, per the RevisitPolicy: the earlier session's
  // keyframe matching most of its features, or the earlier sessions filling the place;
  // nullopt: the frame is new to the map.
  std::optional<std::string> FindKnownView(const internal::StoredKeyframe& frame,
                                           const Pose& X_WC) const;
  std::map<std::string, std::vector<std::uint8_t>> extra_sections;
};

}  // namespace vireloc
