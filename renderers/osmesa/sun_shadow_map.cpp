#include "renderers/osmesa/sun_shadow_map.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "renderers/osmesa/camera_matrices.hpp"
#include "renderers/osmesa/gl_program.hpp"
#include "renderers/osmesa/shader_sources.hpp"

namespace vireloc::render {

Result<SunShadowMap> SunShadowMap::Create(int size_px) {
  if (size_px < 16 || size_px > 8192) {
    return Status::Error("options.shadow_map_size_px = " + std::to_string(size_px) +
                         ": must be in [16, 8192]");
  }
  SunShadowMap map;
  map.size_px_ = size_px;
  Result<std::uint32_t> program = BuildGlProgram("shadow", shaders::ShadowVertex(), "");
  if (!program.ok()) return program.status();
  map.program_ = *program;
  map.clip_from_world_location_ = UniformLocation(map.program_, "u_clip_from_world");

  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size_px, size_px, 0, GL_DEPTH_COMPONENT,
               GL_FLOAT, nullptr);
  // Hardware comparison with bilinear filtering: 2x2 percentage-closer filtering.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const GLfloat lit_border[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, lit_border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  map.depth_texture_ = texture;

  GLuint framebuffer = 0;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Status::Error("shadow map framebuffer is incomplete (status " +
                         std::to_string(status) + ")");
  }
  map.framebuffer_ = framebuffer;
  return map;
}

void SunShadowMap::Update(const GpuScene& scene, const Eigen::Vector3f& travel_direction_W) {
  if (drawn_ && travel_direction_W == drawn_direction_W_) return;
  const Eigen::Matrix4d clip_from_world =
      SunClipFromWorld(travel_direction_W.cast<double>(), scene.min_W(), scene.max_W());
  texture_from_world_ = TextureFromClip() * clip_from_world;
  // Texel side: the clip x extent (2) over size, back in metres.
  texel_m_ = 2.0 / (clip_from_world.row(0).head<3>().norm() * size_px_);

  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, size_px_, size_px_);
  const GLfloat far_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  glUseProgram(program_);
  const Eigen::Matrix4f m = ToFloat(clip_from_world);
  glUniformMatrix4fv(clip_from_world_location_, 1, GL_FALSE, m.data());
  // Slope-scaled offset keeps lit surfaces from shadowing themselves.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  scene.Bind();
  for (const GpuBatch& batch : scene.batches()) scene.Draw(batch);
  glDisable(GL_POLYGON_OFFSET_FILL);
  drawn_ = true;
  drawn_direction_W_ = travel_direction_W;
}

}  // namespace vireloc::render
