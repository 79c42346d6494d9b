// Per-tile lamp lists: every lamp that reaches a drawn pixel is in that pixel's
// tile list (so culling changes no pixel), lists are in slot order, sky tiles are
// empty, and lamps far from a tile's points are dropped from it; a tile is marked
// glossy exactly when one of its pixels carries a glossy id.
#include <catch2/catch.hpp>

#include <algorithm>

#include "renderers/osmesa/lamp_tiles.hpp"

namespace vireloc::render {
namespace {

// A depth image: the top quarter is sky, the rest a floor-like ramp with a nearer
// box on the left, so tiles hold both smooth and discontinuous depth.
std::vector<float> SyntheticDepth(const PinholeModel& pinhole) {
  std::vector<float> depth_m(static_cast<std::size_t>(pinhole.width_px) * pinhole.height_px);
  for (int v = 0; v < pinhole.height_px; ++v) {
    for (int u = 0; u < pinhole.width_px; ++u) {
      float z = 0.0f;
      if (v >= pinhole.height_px / 4) {
        z = 2.0f + 30.0f * static_cast<float>(pinhole.height_px - v) / pinhole.height_px;
      }
      if (u < 150 && v > 200 && v < 330) z = 1.5f + 0.002f * u;
      depth_m[static_cast<std::size_t>(v) * pinhole.width_px + u] = z;
    }
  }
  return depth_m;
}

std::vector<Lamp> Lamps() {
  std::vector<Lamp> lamps;
  const Eigen::Vector3f positions_W[] = {{-4, 0, 3}, {3, 1, 3}, {0, -2, 10}, {6, 2, 25},
                                         {0, 0, 60}, {1.0f, -0.5f, 2.0f}};
  const float ranges_m[] = {3.0f, 5.0f, 4.0f, 8.0f, 2.0f, 0.8f};
  for (int i = 0; i < 6; ++i) {
    Lamp lamp;
    lamp.position_W = positions_W[i];
    lamp.range_m = ranges_m[i];
    lamps.push_back(lamp);
  }
  return lamps;
}

TEST_CASE("every lamp that reaches a drawn pixel is listed for its tile", "[osmesa]") {
  const PinholeModel pinhole;  // 640 x 480
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // W = C here
  const std::vector<float> depth_m = SyntheticDepth(pinhole);
  const std::vector<Lamp> lamps = Lamps();
  const std::vector<int> selected = {0, 1, 3, 5, 2};  // slot k -> lamps[selected[k]]
  const int max_lamps = 8;
  const LampTiles tiles = ComputeLampTiles(depth_m, pinhole, X_WC, lamps, selected, max_lamps);
  REQUIRE(tiles.tiles_x == 40);
  REQUIRE(tiles.tiles_y == 30);
  REQUIRE(tiles.stride == max_lamps + 1);
  REQUIRE(tiles.entries.size() == 40u * 30u * (max_lamps + 1));

  const auto listed = [&](int tile, int slot) {
    const std::int32_t* entry = &tiles.entries[static_cast<std::size_t>(tile) * tiles.stride];
    return std::find(entry + 1, entry + 1 + entry[0], slot) != entry + 1 + entry[0];
  };
  int reached_pixels = 0;
  for (int v = 0; v < pinhole.height_px; ++v) {
    for (int u = 0; u < pinhole.width_px; ++u) {
      const float z = depth_m[static_cast<std::size_t>(v) * pinhole.width_px + u];
      if (z <= 0.0f) continue;
      const Eigen::Vector3f p_C(z * (u - static_cast<float>(pinhole.cx_px)) / 525.0f,
                                z * (v - static_cast<float>(pinhole.cy_px)) / 525.0f, z);
      const int tile = (v / kLampTilePx) * tiles.tiles_x + u / kLampTilePx;
      for (int k = 0; k < static_cast<int>(selected.size()); ++k) {
        const Lamp& lamp = lamps[selected[k]];
        if ((lamp.position_W - p_C).norm() >= lamp.range_m) continue;
        ++reached_pixels;
        INFO("pixel " << u << "," << v << " slot " << k);
        REQUIRE(listed(tile, k));
      }
    }
  }
  CHECK(reached_pixels > 1000);

  int dropped = 0;
  for (int t = 0; t < tiles.tiles_x * tiles.tiles_y; ++t) {
    const std::int32_t* entry = &tiles.entries[static_cast<std::size_t>(t) * tiles.stride];
    REQUIRE(entry[0] >= 0);
    REQUIRE(entry[0] <= static_cast<int>(selected.size()));
    CHECK(std::is_sorted(entry + 1, entry + 1 + entry[0]));
    dropped += static_cast<int>(selected.size()) - entry[0];
    if (t / tiles.tiles_x < 30 / 4) CHECK(entry[0] == 0);  // the sky rows
  }
  // Most tiles are far from most lamps: culling must remove the bulk of the work.
  CHECK(dropped > tiles.tiles_x * tiles.tiles_y * 3);
}

TEST_CASE("lamp tiles use the camera pose", "[osmesa]") {
  PinholeModel pinhole;
  pinhole.width_px = 64;
  pinhole.height_px = 48;
  pinhole.cx_px = 31.5;
  pinhole.cy_px = 23.5;
  const std::vector<float> depth_m(64 * 48, 2.0f);  // a wall 2 m ahead
  Lamp lamp;
  lamp.range_m = 1.0f;
  lamp.position_W = {0.0f, 0.0f, 2.5f};  // 0.5 m behind the wall's centre in W
  const std::vector<Lamp> lamps = {lamp};
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  LampTiles at_origin = ComputeLampTiles(depth_m, pinhole, X_WC, lamps, {0}, 4);
  CHECK(at_origin.entries[0] == 1);
  // Moving the camera 10 m sideways puts the wall far from the lamp.
  X_WC.translation() = Eigen::Vector3d(10.0, 0.0, 0.0);
  LampTiles moved = ComputeLampTiles(depth_m, pinhole, X_WC, lamps, {0}, 4);
  for (int t = 0; t < moved.tiles_x * moved.tiles_y; ++t) {
    CHECK(moved.entries[static_cast<std::size_t>(t) * moved.stride] == 0);
  }
}

TEST_CASE("a tile is glossy exactly when one of its pixels has a glossy id", "[osmesa]") {
  PinholeModel pinhole;
  pinhole.width_px = 40;  // 3 x 2 tiles, the last column and row partly outside
  pinhole.height_px = 20;
  pinhole.cx_px = 19.5;
  pinhole.cy_px = 9.5;
  const std::vector<float> depth_m(40 * 20, 3.0f);
  LampTiles tiles = ComputeLampTiles(depth_m, pinhole, Eigen::Isometry3d::Identity(), {}, {}, 4);
  REQUIRE(tiles.tiles_x == 3);
  REQUIRE(tiles.tiles_y == 2);
  std::vector<std::uint32_t> ids(40 * 20, 1);  // id 1: matte
  ids[5 * 40 + 20] = 2;                          // tile (1, 0): glossy id 2
  ids[19 * 40 + 39] = 2;                         // tile (2, 1), its last pixel
  ids[17 * 40 + 3] = 9;                          // tile (0, 1): id beyond the table
  const std::vector<std::uint8_t> glossy_by_id = {0, 0, 1};
  MarkGlossyTiles(ids, pinhole, glossy_by_id, tiles);
  REQUIRE(tiles.glossy.size() == 6u);
  CHECK(tiles.glossy == std::vector<std::uint8_t>{0, 1, 0, 0, 0, 1});
  // All matte: nothing marked.
  MarkGlossyTiles(std::vector<std::uint32_t>(40 * 20, 1), pinhole, glossy_by_id, tiles);
  CHECK(tiles.glossy == std::vector<std::uint8_t>(6, 0));
}

}  // namespace
}  // namespace vireloc::render
