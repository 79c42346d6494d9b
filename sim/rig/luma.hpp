// Luma of an RGB8 pixel (Rec. 601 weights): the brightness the simulator's
// auto-exposure meters and its detector judges, both reading the rendered image.
#pragma once

#include <cstdint>

namespace vireloc::sim {

inline double Luma(const std::uint8_t* rgb) {
  return 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2];
}

}  // namespace vireloc::sim
