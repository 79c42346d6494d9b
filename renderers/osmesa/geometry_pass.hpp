// The camera's one geometry pass: every batch drawn once into the G-buffer (albedo,
// instance id, depth_m, normal + material), in the scene's batch order, with one
// program for textured and one for untextured batches; back faces of closed meshes
// the camera is outside of are culled (closed_mesh.hpp), which changes no pixel but
// those where a back face tied with its own front face at a silhouette. Cheap per
// fragment on purpose; the lighting runs afterwards once per pixel (see
// shader_sources.hpp).
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/osmesa/gpu_scene.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class GeometryPass {
 public:
  static Result<GeometryPass> Create();
  // Draws into the bound geometry framebuffer (RenderTargets::BeginGeometry(true)).
  void Draw(const GpuScene& scene, const PinholeModel& pinhole,
            const Eigen::Isometry3d& X_WC) const;

 private:
  struct Program {
    std::uint32_t name = 0;
    int clip_from_world = -1, diffuse_rgb = -1, material_index = -1, shininess_code = -1;
  };
  static Result<Program> BuildProgram(bool textured);

  Program untextured_, textured_;
};

}  // namespace vireloc::render
