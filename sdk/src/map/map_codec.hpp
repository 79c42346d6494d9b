// Encoding of the map's own sections: "META" (vocabulary identity and the mapping
// options) and "KFRM" (every keyframe with its features, direct index and BoW).
// Decoding checks every count and index against the vocabulary, so a file that
// passed its checksums but is inconsistent still fails cleanly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "map/keyframe_database.hpp"
#include "map/map_sections.hpp"
#include "vireloc/status.hpp"
#include "vireloc/visual_map.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::internal {

std::vector<std::uint8_t> EncodeMeta(const Vocabulary& vocabulary, const MappingOptions& options,
                                     std::uint32_t keyframe_count);
// Checks the recorded vocabulary identity against `vocabulary`.
Status DecodeMeta(const SectionView& section, const Vocabulary& vocabulary,
                  const std::string& what, MappingOptions* options,
                  std::uint32_t* keyframe_count);

std::vector<std::uint8_t> EncodeKeyframes(const KeyframeDatabase& database);
Status DecodeKeyframes(const SectionView& section, const Vocabulary& vocabulary,
                       std::uint32_t keyframe_count, const std::string& what,
                       KeyframeDatabase* database);

}  // namespace vireloc::internal
