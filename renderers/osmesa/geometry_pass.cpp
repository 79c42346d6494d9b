#include "renderers/osmesa/geometry_pass.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>

#include "renderers/osmesa/camera_matrices.hpp"
#include "renderers/osmesa/gl_program.hpp"
#include "renderers/osmesa/shader_sources.hpp"

namespace vireloc::render {
namespace {

constexpr int kMaterialTextureUnit = 0;

}  // namespace

Result<GeometryPass> GeometryPass::Create() {
  Result<std::uint32_t> program =
      BuildGlProgram("geometry", shaders::GeometryVertex(), shaders::GeometryFragment());
  if (!program.ok()) return program.status();
  GeometryPass pass;
  pass.program_ = *program;
  pass.clip_from_world_ = UniformLocation(pass.program_, "u_clip_from_world");
  pass.diffuse_rgb_ = UniformLocation(pass.program_, "u_diffuse_rgb");
  pass.textured_ = UniformLocation(pass.program_, "u_textured");
  pass.texture_ = UniformLocation(pass.program_, "u_texture");
  pass.material_code_ = UniformLocation(pass.program_, "u_material_code");
  pass.shininess_code_ = UniformLocation(pass.program_, "u_shininess_code");
  glUseProgram(pass.program_);
  glUniform1i(pass.texture_, kMaterialTextureUnit);
  glUseProgram(0);
  return pass;
}

void GeometryPass::Draw(const GpuScene& scene, const PinholeModel& pinhole,
                        const Eigen::Isometry3d& X_WC) const {
  glUseProgram(program_);
  const Eigen::Matrix4f clip_from_world = ToFloat(ClipFromWorld(pinhole, X_WC));
  glUniformMatrix4fv(clip_from_world_, 1, GL_FALSE, clip_from_world.data());
  glActiveTexture(GL_TEXTURE0 + kMaterialTextureUnit);
  scene.Bind();
  const ViewFrustum frustum(pinhole, X_WC);
  GpuScene::VisibleRanges ranges;
  for (const GpuBatch& batch : scene.batches()) {
    // Batches with nothing in view cost no uniform or texture changes either.
    scene.CollectVisible(batch, frustum, ranges);
    if (ranges.empty()) continue;
    const Material& material = scene.materials()[batch.material];
    glUniform3f(diffuse_rgb_, material.diffuse_rgb.x(), material.diffuse_rgb.y(),
                material.diffuse_rgb.z());
    glUniform1i(textured_, batch.texture != 0 ? 1 : 0);
    if (batch.texture != 0) glBindTexture(GL_TEXTURE_2D, batch.texture);
    glUniform1f(material_code_, static_cast<float>(batch.material) / 65535.0f);
    glUniform1f(shininess_code_, std::clamp(material.shininess, 1.0f, 255.0f) / 255.0f);
    scene.DrawRanges(ranges);
  }
}

}  // namespace vireloc::render
