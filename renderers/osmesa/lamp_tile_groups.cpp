#include "renderers/osmesa/lamp_tile_groups.hpp"

#include <map>
#include <utility>

namespace vireloc::render {

std::vector<LampTileGroup> GroupLampTiles(const LampTiles& tiles) {
  std::vector<LampTileGroup> groups;
  std::map<std::pair<std::vector<std::int32_t>, bool>, std::size_t> group_of_key;
  const int tile_count = tiles.tiles_x * tiles.tiles_y;
  for (int t = 0; t < tile_count; ++t) {
    const std::int32_t* entry = &tiles.entries[static_cast<std::size_t>(t) * tiles.stride];
    const bool glossy = !tiles.glossy.empty() && tiles.glossy[t] != 0;
    std::pair<std::vector<std::int32_t>, bool> key(
        std::vector<std::int32_t>(entry + 1, entry + 1 + entry[0]), glossy);
    const auto [it, added] = group_of_key.try_emplace(std::move(key), groups.size());
    if (added) groups.push_back(LampTileGroup{it->first.first, glossy, {}});
    groups[it->second].tiles.push_back(t);
  }
  return groups;
}

}  // namespace vireloc::render
