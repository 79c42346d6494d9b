// The camera's screen pass: reads the G-buffer once per pixel and computes Phong
// lighting (ambient, shadowed sun, lamps, emissive), the sky where no id was drawn,
// and the sensor model (exposure, gain, tone curve, seeded noise, 8-bit rounding).
// Owns its program, uniform locations and the material table texture.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "renderers/osmesa/lamp_tiles.hpp"
#include "renderers/osmesa/render_targets.hpp"
#include "renderers/osmesa/sun_shadow_map.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class LightingPass {
 public:
  static Result<LightingPass> Create(const std::vector<Material>& materials, int max_lamps,
                                     float output_gamma);

  // Draws into the output framebuffer of `targets`. `lamps` index lighting.lamps (see
  // SelectVisibleLamps) and `tiles` lists, per screen tile, which of them to evaluate
  // (ComputeLampTiles on the same lamps); `shadow_map` must be up to date when the
  // sun casts shadows.
  void Draw(const RenderTargets& targets, const SunShadowMap& shadow_map,
            const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC,
            const Lighting& lighting, const std::vector<int>& lamps, const LampTiles& tiles,
            std::uint64_t noise_seed) const;

 private:
  struct Locations {
    int intrinsics = -1, R_WC = -1, camera_W = -1, sky_rgb = -1;
    int ambient_rgb = -1, sun_rgb = -1, to_sun_W = -1;
    int shadows = -1, shadow_from_world = -1, shadow_offset_m = -1;
    int lamp_position_inv_range2 = -1, lamp_axis_spot_start = -1, lamp_rgb_spot_scale = -1;
    int exposure_gain = -1, inv_gamma = -1, noise_levels = -1, seed_key = -1;
  };
  void SetSunUniforms(const SunShadowMap& shadow_map, const Lighting& lighting) const;
  void SetLampUniforms(const Lighting& lighting, const std::vector<int>& lamps) const;
  void UploadLampTiles(const LampTiles& tiles) const;

  float inv_gamma_ = 1.0f;
  std::uint32_t program_ = 0;
  std::uint32_t material_table_ = 0;
  std::uint32_t lamp_tiles_ = 0;  // RG32UI lamp mask + glossy flag per tile, refilled every frame
  std::uint32_t empty_vertex_array_ = 0;
  Locations at_;
};

}  // namespace vireloc::render
