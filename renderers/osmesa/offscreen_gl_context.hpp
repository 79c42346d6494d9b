// The one place that knows how the GL context is made: an OSMesa (llvmpipe) core
// profile context. Everything else in this folder only needs "a current GL 3.3+
// core context", so an EGL-surfaceless backend (OSMesa is gone from Mesa 25.1 on)
// can replace this file without touching the GL passes.
#pragma once

#include <memory>
#include <string>

#include "vireloc/status.hpp"

namespace vireloc::render {

class OffscreenGlContext {
 public:
  // A core-profile (>= 3.3) context with a default framebuffer of width x height RGBA8
  // pixels, and a depth buffer of `depth_bits` (0 = none; the camera draws into its
  // own framebuffer objects and needs none).
  static Result<OffscreenGlContext> Create(int width_px, int height_px, int depth_bits);

  OffscreenGlContext(OffscreenGlContext&&) noexcept;
  OffscreenGlContext& operator=(OffscreenGlContext&&) noexcept;
  ~OffscreenGlContext();

  // Binds the context to the calling thread; false if the driver refused.
  bool MakeCurrent();

  // Renderer and version strings, for logs and bench output.
  std::string Description();

 private:
  struct Impl;
  explicit OffscreenGlContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc::render
