// The object map inside the VisualMap file: its bytes (ObjectMap::Serialize) go into
// the map's "OBJM" section, which the file format frames, checksums and writes
// atomically with the rest (visual_map.hpp, SetSection / Section).
#pragma once

#include <utility>

#include "vireloc/object_map.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc {

inline constexpr const char* kObjectMapSectionTag = "OBJM";

// Replaces the objects stored in `map` (kept in memory; VisualMap::Save writes them).
inline Status StoreObjectMap(VisualMap& map, const ObjectMap& objects) {
  return map.SetSection(kObjectMapSectionTag, objects.Serialize());
}

// The objects stored in `map`: an empty ObjectMap when the map has no object section
// (a point-only map), an error naming the section when its bytes are damaged.
inline Result<ObjectMap> LoadObjectMap(const VisualMap& map) {
  const auto bytes = map.Section(kObjectMapSectionTag);
  if (!bytes) return ObjectMap{};
  return ObjectMap::Deserialize(bytes->data(), bytes->size(),
                                std::string("visual map section ") + kObjectMapSectionTag);
}

}  // namespace vireloc
