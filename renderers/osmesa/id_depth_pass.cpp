#include "renderers/osmesa/id_depth_pass.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "renderers/osmesa/camera_matrices.hpp"
#include "renderers/osmesa/gl_program.hpp"
#include "renderers/osmesa/shader_sources.hpp"

namespace vireloc::render {

Result<IdDepthPass> IdDepthPass::Create() {
  Result<std::uint32_t> program =
      BuildGlProgram("ids+depth", shaders::IdDepthVertex(), shaders::IdDepthFragment());
  if (!program.ok()) return program.status();
  IdDepthPass pass;
  pass.program_ = *program;
  pass.clip_from_world_location_ = UniformLocation(pass.program_, "u_clip_from_world");
  return pass;
}

void IdDepthPass::Draw(const GpuScene& scene, const PinholeModel& pinhole,
                       const Eigen::Isometry3d& X_WC) const {
  glUseProgram(program_);
  const Eigen::Matrix4f clip_from_world = ToFloat(ClipFromWorld(pinhole, X_WC));
  glUniformMatrix4fv(clip_from_world_location_, 1, GL_FALSE, clip_from_world.data());
  scene.Bind();
  const ViewFrustum frustum(pinhole, X_WC);
  // Back faces skipped exactly as in GeometryPass::Draw, so both passes keep the
  // same fragment at every pixel.
  GpuScene::VisibleRanges ranges;
  for (const GpuBatch& batch : scene.batches()) {
    scene.CollectVisible(batch, frustum, ranges);
    scene.DrawRangesSkippingBackFaces(ranges);
  }
}

}  // namespace vireloc::render
