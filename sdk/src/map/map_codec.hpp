// Encoding of the map's own sections: "META" (vocabulary identity and the mapping
// options), "KFRM" (every keyframe with its features, direct index and BoW) and
// "SESS" (the session count and each keyframe's session; absent in maps from before
// sessions were recorded, which read as one session).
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

// Session ids never decrease along the keyframe ids (keyframes are appended).
std::vector<std::uint8_t> EncodeSessions(std::uint32_t session_count,
                                         const std::vector<std::uint32_t>& keyframe_sessions);
Status DecodeSessions(const SectionView& section, std::uint32_t keyframe_count,
                      const std::string& what, std::uint32_t* session_count,
                      std::vector<std::uint32_t>* keyframe_sessions);

}  // namespace vireloc::internal
