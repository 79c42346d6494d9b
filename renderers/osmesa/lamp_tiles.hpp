// Per-tile lamp lists for the lighting pass. The screen is cut into square tiles;
// for each tile the CPU keeps only the lamps whose range sphere reaches the
// camera-frame bounding box of the points drawn in that tile (from the depth image
// the geometry pass produced). A lamp contributes exactly nothing beyond its range,
// so dropping the others changes no pixel, while llvmpipe, which runs every loop
// iteration for a whole pixel block even when all its pixels `continue`, now runs
// only the lamps that can reach the block. Pure CPU geometry, no GL, so it is testable.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"

namespace vireloc::render {

// Side of a tile in pixels: a multiple of llvmpipe's 4 x 4 shading block, so every
// block lies in one tile and all its pixels loop over the same lamps.
constexpr int kLampTilePx = 16;

struct LampTiles {
  int tiles_x = 0;
  int tiles_y = 0;
  // Row-major per tile (tile (tx, ty) at ty * tiles_x + tx), `stride` entries each:
  // the count n, then n slots into the shader's lamp arrays in increasing order
  // (slot k is lamps_selected[k]), so lamps are summed in the same order as before.
  int stride = 0;
  std::vector<std::int32_t> entries;
  // Per tile (same order), 1 if some pixel drawn there may be glossy (see
  // MarkGlossyTiles), else 0; empty until marked, which means "all matte".
  std::vector<std::uint8_t> glossy;
};

// `depth_m` is the camera's depth image (width x height, row 0 = image row v = 0,
// 0 = nothing drawn); pixel (u, v) at depth z is the point z * ((u - cx) / fx,
// (v - cy) / fy, 1) in C, the same point the lighting shader lights. `selected`
// indexes `lamps` (see SelectVisibleLamps) and has at most `max_lamps` entries.
LampTiles ComputeLampTiles(const std::vector<float>& depth_m, const PinholeModel& pinhole,
                           const Eigen::Isometry3d& X_WC, const std::vector<Lamp>& lamps,
                           const std::vector<int>& selected, int max_lamps);

// Fills tiles.glossy from the id image (width x height, row 0 = image row v = 0):
// a tile is glossy if any of its pixels carries an id i with glossy_by_id[i] != 0
// (ids outside the table count as matte). Why: llvmpipe runs both sides of a
// per-pixel `if`, so the lighting pass paid a specular pow per lamp on every matte
// pixel; with a per-tile flag it runs the lamp loop without highlights wherever a
// tile holds no glossy surface, and the picture stays the same.
void MarkGlossyTiles(const std::vector<std::uint32_t>& instance_ids, const PinholeModel& pinhole,
                     const std::vector<std::uint8_t>& glossy_by_id, LampTiles& tiles);

}  // namespace vireloc::render
