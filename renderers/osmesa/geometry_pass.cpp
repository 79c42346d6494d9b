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

Result<GeometryPass::Program> GeometryPass::BuildProgram(bool textured) {
  Result<std::uint32_t> built =
      BuildGlProgram(textured ? "geometry (textured)" : "geometry", shaders::GeometryVertex(),
                     shaders::GeometryFragment(textured));
  if (!built.ok()) return built.status();
  Program program;
  program.name = *built;
  program.clip_from_world = UniformLocation(program.name, "u_clip_from_world");
  program.diffuse_rgb = UniformLocation(program.name, "u_diffuse_rgb");
  program.material_index = UniformLocation(program.name, "u_material_index");
  program.shininess_code = UniformLocation(program.name, "u_shininess_code");
  glUseProgram(program.name);
  glUniform1i(UniformLocation(program.name, "u_texture"), kMaterialTextureUnit);
  glUseProgram(0);
  return program;
}

Result<GeometryPass> GeometryPass::Create() {
  Result<Program> untextured = BuildProgram(false);
  if (!untextured.ok()) return untextured.status();
  Result<Program> textured = BuildProgram(true);
  if (!textured.ok()) return textured.status();
  GeometryPass pass;
  pass.untextured_ = *untextured;
  pass.textured_ = *textured;
  return pass;
}

void GeometryPass::Draw(const GpuScene& scene, const PinholeModel& pinhole,
                        const Eigen::Isometry3d& X_WC) const {
  const Eigen::Matrix4f clip_from_world = ToFloat(ClipFromWorld(pinhole, X_WC));
  for (const Program* program : {&untextured_, &textured_}) {
    glUseProgram(program->name);
    glUniformMatrix4fv(program->clip_from_world, 1, GL_FALSE, clip_from_world.data());
  }
  glActiveTexture(GL_TEXTURE0 + kMaterialTextureUnit);
  scene.Bind();
  const ViewFrustum frustum(pinhole, X_WC);
  GpuScene::VisibleRanges ranges;
  const Program* current = &textured_;  // the one the loop above left in use
  for (const GpuBatch& batch : scene.batches()) {
    // Batches with nothing in view cost no uniform or texture changes either.
    scene.CollectVisible(batch, frustum, ranges);
    if (ranges.empty()) continue;
    const Program* program = batch.texture != 0 ? &textured_ : &untextured_;
    if (program != current) glUseProgram(program->name);
    current = program;
    const Material& material = scene.materials()[batch.material];
    glUniform3f(program->diffuse_rgb, material.diffuse_rgb.x(), material.diffuse_rgb.y(),
                material.diffuse_rgb.z());
    if (batch.texture != 0) glBindTexture(GL_TEXTURE_2D, batch.texture);
    glUniform1ui(program->material_index, static_cast<GLuint>(batch.material));
    glUniform1f(program->shininess_code,
                std::clamp(material.shininess, 1.0f, 255.0f) / 255.0f);
    // Back faces of closed meshes seen from outside are always hidden by the mesh's
    // own front faces (closed_mesh.hpp), yet llvmpipe rasterized, interpolated and
    // depth-tested them like any other; skipping them leaves every pixel as it was.
    scene.DrawRangesSkippingBackFaces(ranges);
  }
}

}  // namespace vireloc::render
