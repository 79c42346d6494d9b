// The sun's shadow map: one orthographic depth image of the whole scene along the
// sun direction. The scene is static, so the map is redrawn only when the sun
// direction changes, not per frame.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "renderers/osmesa/gpu_scene.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class SunShadowMap {
 public:
  static Result<SunShadowMap> Create(int size_px);

  // Redraws the map if `travel_direction_W` differs from the last one drawn. Leaves
  // the framebuffer binding and viewport to the caller to restore.
  void Update(const GpuScene& scene, const Eigen::Vector3f& travel_direction_W);

  std::uint32_t depth_texture() const { return depth_texture_; }
  // World -> shadow texture coordinates (s, t, depth in [0, 1]).
  const Eigen::Matrix4d& texture_from_world() const { return texture_from_world_; }
  // World size of one texel, for the normal offset that avoids self-shadowing.
  double texel_m() const { return texel_m_; }

 private:
  int size_px_ = 0;
  std::uint32_t framebuffer_ = 0;
  std::uint32_t depth_texture_ = 0;
  std::uint32_t program_ = 0;
  int clip_from_world_location_ = -1;
  bool drawn_ = false;
  Eigen::Vector3f drawn_direction_W_ = Eigen::Vector3f::Zero();
  Eigen::Matrix4d texture_from_world_ = Eigen::Matrix4d::Identity();
  double texel_m_ = 0.0;
};

}  // namespace vireloc::render
