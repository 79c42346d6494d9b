// Screen tiles sorted into groups that share one lamp list and glossy flag, so the
// lighting pass can draw each group with a program made for exactly that many
// lamps. Why: in llvmpipe a per-pixel loop over a per-tile list reads every lamp's
// constants with per-lane gathers (the index is not known to be uniform) and runs
// the loop bookkeeping per pass; a program whose lamp count is a compile-time
// constant unrolls the loop, and the group's lamps sit in uniform slots 0..n-1
// read with constant indices. Pure CPU, no GL, so it is testable.
#pragma once

#include <cstdint>
#include <vector>

#include "renderers/osmesa/lamp_tiles.hpp"

namespace vireloc::render {

struct LampTileGroup {
  // Lamp slots (see LampTiles) in increasing order: the order the shader sums them.
  std::vector<std::int32_t> slots;
  bool glossy = false;
  // Row-major tile indices (ty * tiles_x + tx), increasing.
  std::vector<int> tiles;
};

// Every tile of `tiles` in exactly one group; groups in order of their first tile.
std::vector<LampTileGroup> GroupLampTiles(const LampTiles& tiles);

}  // namespace vireloc::render
