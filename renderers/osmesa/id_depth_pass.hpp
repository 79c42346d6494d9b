// The cheap geometry pass: instance ids and metric depth only, no lighting, no
// textures, no sky (the cleared targets already read "nothing hit").
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/osmesa/gpu_scene.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class IdDepthPass {
 public:
  static Result<IdDepthPass> Create();
  // Draws into the currently bound render targets (ids and depth attachments).
  void Draw(const GpuScene& scene, const PinholeModel& pinhole,
            const Eigen::Isometry3d& X_WC) const;

 private:
  std::uint32_t program_ = 0;
  int clip_from_world_location_ = -1;
};

}  // namespace vireloc::render
