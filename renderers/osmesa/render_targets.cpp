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

}  // namespace

Result<RenderTargets> RenderTargets::Create(int width_px, int height_px) {
  RenderTargets targets;
  targets.width_px_ = width_px;
  targets.height_px_ = height_px;
  GLuint framebuffer = 0;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            MakeRenderbuffer(GL_RGBA8, width_px, height_px));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER,
                            MakeRenderbuffer(GL_R32UI, width_px, height_px));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_RENDERBUFFER,
                            MakeRenderbuffer(GL_R32F, width_px, height_px));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            MakeRenderbuffer(GL_DEPTH_COMPONENT32F, width_px, height_px));
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Status::Error("camera framebuffer " + std::to_string(width_px) + "x" +
                         std::to_string(height_px) + " is incomplete (status " +
                         std::to_string(status) + ")");
  }
  if (const std::string error = PendingGlError(); !error.empty()) {
    return Status::Error("creating the camera framebuffer failed: " + error);
  }
  targets.framebuffer_ = framebuffer;
  return targets;
}

void RenderTargets::BeginFrame(bool with_rgb) const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_px_, height_px_);
  const GLenum all[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  const GLenum no_rgb[] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, with_rgb ? all : no_rgb);
  const GLuint no_id[] = {0, 0, 0, 0};
  const GLfloat no_depth[] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferuiv(GL_COLOR, 1, no_id);
  glClearBufferfv(GL_COLOR, 2, no_depth);
  const GLfloat far_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  // The sky pass overwrites every colour pixel nothing was drawn on, so colour
  // needs no clear.
}

void RenderTargets::ReadBack(bool with_rgb, CameraFrame& frame) const {
  const std::size_t pixels = static_cast<std::size_t>(width_px_) * height_px_;
  frame.width_px = width_px_;
  frame.height_px = height_px_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (with_rgb) {
    frame.rgb.resize(pixels * 3);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width_px_, height_px_, GL_RGB, GL_UNSIGNED_BYTE, frame.rgb.data());
  } else {
    frame.rgb.clear();
  }
  frame.instance_ids.resize(pixels);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, width_px_, height_px_, GL_RED_INTEGER, GL_UNSIGNED_INT,
               frame.instance_ids.data());
  frame.depth_m.resize(pixels);
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, width_px_, height_px_, GL_RED, GL_FLOAT, frame.depth_m.data());
}

}  // namespace vireloc::render
