// Tile groups: every tile lands in exactly one group, whose lamp list and glossy
// flag are the tile's own, no two groups share both, and groups keep tiles in order.
#include <catch2/catch.hpp>

#include <set>
#include <utility>

#include "renderers/osmesa/lamp_tile_groups.hpp"

namespace vireloc::render {
namespace {

// 5 x 3 tiles with lamp lists that repeat in a pattern, glossy every fourth tile.
LampTiles PatternTiles() {
  LampTiles tiles;
  tiles.tiles_x = 5;
  tiles.tiles_y = 3;
  tiles.stride = 4;
  tiles.entries.assign(15 * 4, 0);
  tiles.glossy.assign(15, 0);
  const std::vector<std::vector<std::int32_t>> lists = {{}, {0}, {0, 2}, {1, 2, 5}, {0, 2}};
  for (int t = 0; t < 15; ++t) {
    const std::vector<std::int32_t>& list = lists[t % lists.size()];
    std::int32_t* entry = &tiles.entries[static_cast<std::size_t>(t) * 4];
    entry[0] = static_cast<std::int32_t>(list.size());
    for (std::size_t k = 0; k < list.size(); ++k) entry[1 + k] = list[k];
    tiles.glossy[t] = t % 4 == 3;
  }
  return tiles;
}

TEST_CASE("every tile is in the one group of its lamp list and glossy flag", "[osmesa]") {
  const LampTiles tiles = PatternTiles();
  const std::vector<LampTileGroup> groups = GroupLampTiles(tiles);
  std::vector<int> seen(15, 0);
  std::set<std::pair<std::vector<std::int32_t>, bool>> keys;
  int previous_first = -1;
  for (const LampTileGroup& group : groups) {
    REQUIRE_FALSE(group.tiles.empty());
    CHECK(keys.insert({group.slots, group.glossy}).second);  // no two groups alike
    CHECK(group.tiles.front() > previous_first);  // groups by their first tile
    previous_first = group.tiles.front();
    for (std::size_t i = 0; i < group.tiles.size(); ++i) {
      const int t = group.tiles[i];
      if (i > 0) CHECK(t > group.tiles[i - 1]);
      ++seen[t];
      const std::int32_t* entry = &tiles.entries[static_cast<std::size_t>(t) * tiles.stride];
      CHECK(group.slots == std::vector<std::int32_t>(entry + 1, entry + 1 + entry[0]));
      CHECK(group.glossy == (tiles.glossy[t] != 0));
    }
  }
  CHECK(seen == std::vector<int>(15, 1));
  // 4 distinct lists ({0, 2} twice in the pattern), some of each glossy and matte.
  CHECK(groups.size() > 4);
  CHECK(groups.size() <= 8);
}

TEST_CASE("tiles never marked glossy group as matte", "[osmesa]") {
  LampTiles tiles = PatternTiles();
  tiles.glossy.clear();  // "all matte"
  const std::vector<LampTileGroup> groups = GroupLampTiles(tiles);
  CHECK(groups.size() == 4);
  for (const LampTileGroup& group : groups) CHECK_FALSE(group.glossy);
}

}  // namespace
}  // namespace vireloc::render
