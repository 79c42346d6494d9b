// The camera's screen pass: reads the G-buffer once per pixel and computes Phong
// lighting (ambient, shadowed sun, lamps, emissive), the sky where no id was drawn,
// and the sensor model (exposure, gain, tone curve, seeded noise, 8-bit rounding).
// The screen is drawn tile group by tile group (lamp_tile_groups.hpp), each with a
// program made for its lamp count and for the frame's sun, shadow and noise
// settings (shaders::LightingVariant); programs are compiled on first use and kept.
// Owns its programs, uniform locations, the material table and the tile vertices.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "renderers/osmesa/lamp_tile_groups.hpp"
#include "renderers/osmesa/lamp_tiles.hpp"
#include "renderers/osmesa/render_targets.hpp"
#include "renderers/osmesa/shader_sources.hpp"
#include "renderers/osmesa/sun_shadow_map.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class LightingPass {
 public:
  // Also compiles the costliest program (max_lamps spot lamps, glossy, shadowed sun,
  // noise), so a shader that cannot build fails here rather than mid-frame.
  // `exact_powers`: see OsmesaCameraOptions.
  static Result<LightingPass> Create(const std::vector<Material>& materials, int max_lamps,
                                     float output_gamma, bool exact_powers);

  // Draws into the output framebuffer of `targets`, every pixel exactly once;
  // returns the number of tile groups drawn (one glUseProgram, up to two draws each).
  // `lamps` index lighting.lamps (see SelectVisibleLamps) and `tiles` lists, per
  // screen tile, which of them to evaluate (ComputeLampTiles on the same lamps);
  // `shadow_map` must be up to date when the sun casts shadows.
  int Draw(const RenderTargets& targets, const SunShadowMap& shadow_map,
           const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC, const Lighting& lighting,
           const std::vector<int>& lamps, const LampTiles& tiles, std::uint64_t noise_seed);

 private:
  struct FrameState;  // what every program of one frame is given (lighting_pass.cpp)
  struct Locations {
    int intrinsics = -1, R_WC = -1, camera_W = -1, sky_rgb = -1, ndc_per_px = -1;
    int ambient_rgb = -1, sun_rgb = -1, to_sun_W = -1;
    int shadow_from_world = -1, shadow_offset_m = -1;
    int lamp_position_inv_range2 = -1, lamp_axis_spot_start = -1, lamp_rgb_spot_scale = -1;
    int exposure = -1, full_well_electrons = -1, gain_per_electron = -1, read_noise_variance = -1,
        inv_gamma = -1, seed_key = -1;
  };
  struct Program {
    std::uint32_t name = 0;
    Locations at;
    std::uint64_t frame = 0;  // the last frame whose FrameState it was given
  };
  static Result<Program> BuildProgram(const shaders::LightingVariant& variant);
  FrameState MakeFrameState(const SunShadowMap& shadow_map, const PinholeModel& pinhole,
                            const Eigen::Isometry3d& X_WC, const Lighting& lighting,
                            std::uint64_t noise_seed) const;
  Program& ProgramFor(const shaders::LightingVariant& variant);
  // Makes the group's program current, with this frame's uniforms; returns its locations.
  const Locations& UseGroupProgram(const FrameState& frame, const LampTileGroup& group,
                                   bool spots);
  void SetFrameUniforms(const Program& program, const FrameState& frame) const;
  void BindFrameTextures(const SunShadowMap& shadow_map) const;

  float inv_gamma_ = 1.0f;
  bool exact_powers_ = false;
  std::map<std::uint32_t, Program> programs_;  // by VariantKey
  std::uint64_t frame_count_ = 0;
  std::uint32_t material_table_ = 0;
  std::uint32_t tile_vertex_array_ = 0;
  std::uint32_t tile_vertex_buffer_ = 0;  // refilled every frame
};

}  // namespace vireloc::render
