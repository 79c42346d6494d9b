// VisualMap's private state, shared by the map's own files and PointRelocalizer.
#pragma once

#include <map>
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
  std::map<std::string, std::vector<std::uint8_t>> extra_sections;
};

}  // namespace vireloc
