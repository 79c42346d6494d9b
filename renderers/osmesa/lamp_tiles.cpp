#include "renderers/osmesa/lamp_tiles.hpp"

#include <algorithm>
#include <limits>

namespace vireloc::render {
namespace {

// Camera-frame bounding box of the points drawn in one tile; empty if none.
struct TileBox {
  Eigen::Vector3f min_C = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f max_C = Eigen::Vector3f::Constant(-std::numeric_limits<float>::max());
  bool empty() const { return min_C.z() > max_C.z(); }
  void Add(const Eigen::Vector3f& p_C) {
    min_C = min_C.cwiseMin(p_C);
    max_C = max_C.cwiseMax(p_C);
  }
};

// Adds the drawn pixels u in [u_begin, u_end) of one image row to `box`.
void AddRowSegment(const float* row, const float* x_per_z, float y_per_z, int u_begin,
                   int u_end, TileBox& box) {
  float min_x = box.min_C.x(), max_x = box.max_C.x();
  float min_z = box.min_C.z(), max_z = box.max_C.z();
  bool any = false;
  for (int u = u_begin; u < u_end; ++u) {
    const float z = row[u];
    if (!(z > 0.0f)) continue;  // sky: not lit
    const float x = z * x_per_z[u];
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_z = std::min(min_z, z);
    max_z = std::max(max_z, z);
    any = true;
  }
  if (!any) return;
  // y = z * y_per_z is monotonic in z along a row, so its extremes are at z's.
  box.Add(Eigen::Vector3f(min_x, min_z * y_per_z, min_z));
  box.Add(Eigen::Vector3f(max_x, max_z * y_per_z, max_z));
}

std::vector<TileBox> TileBoxes(const std::vector<float>& depth_m, const PinholeModel& pinhole,
                               int tiles_x, int tiles_y) {
  // Why per-column factors and one box per tile row segment: this runs on the main
  // thread while llvmpipe's rasterizer threads wait for it, once per pixel, so it
  // multiplies instead of dividing and folds a whole run of pixels into each box.
  std::vector<TileBox> boxes(static_cast<std::size_t>(tiles_x) * tiles_y);
  std::vector<float> x_per_z(pinhole.width_px);
  for (int u = 0; u < pinhole.width_px; ++u) {
    x_per_z[u] = static_cast<float>((u - pinhole.cx_px) / pinhole.fx_px);
  }
  for (int v = 0; v < pinhole.height_px; ++v) {
    const float y_per_z = static_cast<float>((v - pinhole.cy_px) / pinhole.fy_px);
    const float* row = &depth_m[static_cast<std::size_t>(v) * pinhole.width_px];
    TileBox* box_row = &boxes[static_cast<std::size_t>(v / kLampTilePx) * tiles_x];
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int u_end = std::min(pinhole.width_px, (tx + 1) * kLampTilePx);
      AddRowSegment(row, x_per_z.data(), y_per_z, tx * kLampTilePx, u_end, box_row[tx]);
    }
  }
  return boxes;
}

// True unless every point of `box` is clearly beyond `range_m` from `p_C`. The
// margin covers the float rounding of the shader's own (world-frame) distances, so
// a lamp is never dropped from a tile where it lights a pixel.
bool SphereReachesBox(const Eigen::Vector3f& p_C, float range_m, const TileBox& box) {
  const Eigen::Vector3f nearest_C = p_C.cwiseMax(box.min_C).cwiseMin(box.max_C);
  const float reach_m = range_m * 1.001f + 0.01f;
  return (nearest_C - p_C).squaredNorm() < reach_m * reach_m;
}

}  // namespace

LampTiles ComputeLampTiles(const std::vector<float>& depth_m, const PinholeModel& pinhole,
                           const Eigen::Isometry3d& X_WC, const std::vector<Lamp>& lamps,
                           const std::vector<int>& selected, int max_lamps) {
  LampTiles tiles;
  tiles.tiles_x = (pinhole.width_px + kLampTilePx - 1) / kLampTilePx;
  tiles.tiles_y = (pinhole.height_px + kLampTilePx - 1) / kLampTilePx;
  tiles.stride = max_lamps + 1;
  tiles.entries.assign(static_cast<std::size_t>(tiles.tiles_x) * tiles.tiles_y * tiles.stride,
                       0);
  const std::vector<TileBox> boxes = TileBoxes(depth_m, pinhole, tiles.tiles_x, tiles.tiles_y);
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  const int count = std::min<int>(max_lamps, static_cast<int>(selected.size()));
  std::vector<Eigen::Vector3f> lamps_C(count);
  for (int k = 0; k < count; ++k) {
    lamps_C[k] = (X_CW * lamps[selected[k]].position_W.cast<double>()).cast<float>();
  }
  for (std::size_t t = 0; t < boxes.size(); ++t) {
    if (boxes[t].empty()) continue;
    std::int32_t* entry = &tiles.entries[t * tiles.stride];
    for (int k = 0; k < count; ++k) {
      if (SphereReachesBox(lamps_C[k], lamps[selected[k]].range_m, boxes[t])) {
        entry[1 + entry[0]++] = k;
      }
    }
  }
  return tiles;
}

void MarkGlossyTiles(const std::vector<std::uint32_t>& instance_ids, const PinholeModel& pinhole,
                     const std::vector<std::uint8_t>& glossy_by_id, LampTiles& tiles) {
  tiles.glossy.assign(static_cast<std::size_t>(tiles.tiles_x) * tiles.tiles_y, 0);
  const auto glossy = [&](std::uint32_t id) {
    return id < glossy_by_id.size() && glossy_by_id[id] != 0;
  };
  for (int v = 0; v < pinhole.height_px; ++v) {
    const std::uint32_t* row = &instance_ids[static_cast<std::size_t>(v) * pinhole.width_px];
    std::uint8_t* flag_row =
        &tiles.glossy[static_cast<std::size_t>(v / kLampTilePx) * tiles.tiles_x];
    for (int tx = 0; tx < tiles.tiles_x; ++tx) {
      // Why per tile segment: once a tile is marked, the rest of its pixels cannot
      // change the flag, and in scenes where most surfaces are glossy that is
      // almost every pixel after a tile's first row.
      if (flag_row[tx] != 0) continue;
      const int u_end = std::min(pinhole.width_px, (tx + 1) * kLampTilePx);
      for (int u = tx * kLampTilePx; u < u_end; ++u) {
        if (glossy(row[u])) {
          flag_row[tx] = 1;
          break;
        }
      }
    }
  }
}

}  // namespace vireloc::render
