#include "renderers/osmesa/render_targets.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "renderers/osmesa/gl_program.hpp"

namespace vireloc::render {
namespace {

GLuint MakeRenderbuffer(GLenum format, int width_px, int height_px) {
  GLuint name = 0;
  glGenRenderbuffers(1, &name);
  glBindRenderbuffer(GL_RENDERBUFFER, name);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width_px, height_px);
  return name;
}

// A texture read back with texelFetch only: one level, nearest filtering (integer
// textures require it, and a mipmapped filter would leave it incomplete).
GLuint MakeTargetTexture(GLenum internal_format, GLenum format, GLenum type, int width_px,
                         int height_px) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width_px, height_px, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  return name;
}

Status CheckComplete(const char* what, int width_px, int height_px) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return Status::Ok();
  return Status::Error(std::string("camera ") + what + " framebuffer " +
                       std::to_string(width_px) + "x" + std::to_string(height_px) +
                       " is incomplete (status " + std::to_string(status) + ")");
}

}  // namespace

Result<RenderTargets> RenderTargets::Create(int width_px, int height_px) {
  RenderTargets t;
  t.width_px_ = width_px;
  t.height_px_ = height_px;
  t.surface_ =
      MakeTargetTexture(GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT, width_px, height_px);
  t.ids_ = MakeTargetTexture(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, width_px, height_px);
  t.depth_ = MakeTargetTexture(GL_R32F, GL_RED, GL_FLOAT, width_px, height_px);
  GLuint framebuffers[2] = {0, 0};
  glGenFramebuffers(2, framebuffers);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffers[0]);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.surface_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t.ids_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, t.depth_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            MakeRenderbuffer(GL_DEPTH_COMPONENT32F, width_px, height_px));
  Status geometry = CheckComplete("geometry", width_px, height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffers[1]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            MakeRenderbuffer(GL_RGBA8, width_px, height_px));
  Status output = CheckComplete("output", width_px, height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!geometry.ok()) return geometry;
  if (!output.ok()) return output;
  if (const std::string error = PendingGlError(); !error.empty()) {
    return Status::Error("creating the camera framebuffers failed: " + error);
  }
  t.geometry_framebuffer_ = framebuffers[0];
  t.output_framebuffer_ = framebuffers[1];
  return t;
}

void RenderTargets::BeginGeometry(bool with_rgb) const {
  glBindFramebuffer(GL_FRAMEBUFFER, geometry_framebuffer_);
  glViewport(0, 0, width_px_, height_px_);
  const GLenum all[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  const GLenum ids_depth[] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, with_rgb ? all : ids_depth);
  // The surface is cleared too: its depth word of 0 is how lighting tells the sky.
  const GLuint no_id[] = {0, 0, 0, 0};
  const GLfloat no_depth[] = {0.0f, 0.0f, 0.0f, 0.0f};
  if (with_rgb) glClearBufferuiv(GL_COLOR, 0, no_id);
  glClearBufferuiv(GL_COLOR, 1, no_id);
  glClearBufferfv(GL_COLOR, 2, no_depth);
  const GLfloat far_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
}

void RenderTargets::BeginLighting(int unit) const {
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer_);
  glViewport(0, 0, width_px_, height_px_);
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, surface_);
}

void RenderTargets::ReadRgb(CameraFrame& frame) {
  // Why RGBA: it is the renderbuffer's own layout, so Mesa copies rows as they are;
  // asking for GL_RGB sent every pixel through its generic format converter, which
  // is slower than dropping the fourth byte here.
  const std::size_t pixels = static_cast<std::size_t>(width_px_) * height_px_;
  rgba_.resize(pixels * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, output_framebuffer_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  frame.rgb.resize(pixels * 3);
  const std::uint8_t* from = rgba_.data();
  std::uint8_t* to = frame.rgb.data();
  for (std::size_t i = 0; i < pixels; ++i, from += 4, to += 3) {
    to[0] = from[0];
    to[1] = from[1];
    to[2] = from[2];
  }
}

void RenderTargets::ReadIdsAndDepth(CameraFrame& frame) const {
  const std::size_t pixels = static_cast<std::size_t>(width_px_) * height_px_;
  frame.width_px = width_px_;
  frame.height_px = height_px_;
  frame.rgb.clear();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, geometry_framebuffer_);
  frame.instance_ids.resize(pixels);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, width_px_, height_px_, GL_RED_INTEGER, GL_UNSIGNED_INT,
               frame.instance_ids.data());
  frame.depth_m.resize(pixels);
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, width_px_, height_px_, GL_RED, GL_FLOAT, frame.depth_m.data());
}

}  // namespace vireloc::render
