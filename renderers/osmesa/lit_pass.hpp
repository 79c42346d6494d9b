// The camera's full geometry pass: every batch drawn once with the lit shader into
// the three render targets, then the sky triangle behind everything. Owns its two
// GL programs and their uniform locations.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "renderers/osmesa/gpu_scene.hpp"
#include "renderers/osmesa/sun_shadow_map.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class LitPass {
 public:
  static Result<LitPass> Create(int max_lamps, float output_gamma);

  // Draws into the currently bound render targets. `lamps` are indices into
  // lighting.lamps (see SelectVisibleLamps); `shadow_map` must be up to date.
  void Draw(const GpuScene& scene, const SunShadowMap& shadow_map, const PinholeModel& pinhole,
            const Eigen::Isometry3d& X_WC, const Lighting& lighting,
            const std::vector<int>& lamps, std::uint64_t noise_seed) const;

 private:
  struct SensorLocations {
    int exposure_gain = -1, inv_gamma = -1, noise_levels = -1, seed_key = -1;
  };
  struct Locations {
    int clip_from_world = -1, camera_W = -1;
    int diffuse_rgb = -1, emissive_rgb = -1, specular = -1, shininess = -1;
    int textured = -1, texture = -1;
    int ambient_rgb = -1, sun_rgb = -1, to_sun_W = -1;
    int shadows = -1, shadow_map = -1, shadow_from_world = -1, shadow_offset_m = -1;
    int lamp_count = -1, lamp_position_range = -1, lamp_axis_cos_outer = -1,
        lamp_rgb_cos_inner = -1;
    SensorLocations sensor;
  };

  void SetLightingUniforms(const SunShadowMap& shadow_map, const Eigen::Isometry3d& X_WC,
                           const Lighting& lighting, const std::vector<int>& lamps) const;
  void SetSensorUniforms(const SensorLocations& at, const Lighting& lighting,
                         std::uint64_t noise_seed) const;
  void DrawSky(const Lighting& lighting, std::uint64_t noise_seed) const;

  int max_lamps_ = 0;
  float inv_gamma_ = 1.0f;
  std::uint32_t lit_program_ = 0;
  std::uint32_t sky_program_ = 0;
  std::uint32_t empty_vertex_array_ = 0;
  Locations lit_;
  SensorLocations sky_sensor_;
  int sky_rgb_location_ = -1;
};

}  // namespace vireloc::render
