// The camera's framebuffers. The geometry framebuffer holds the G-buffer the one
// geometry pass writes: the packed surface (RGBA32UI, shader_sources.hpp), instance
// id (R32UI) and depth_m (R32F), with a float depth buffer for the depth test. The
// output framebuffer holds the final RGB8 the lighting pass writes. The reads copy
// them straight into a CameraFrame: GL's first row is the image top because the
// projection flips y, so no row flipping is needed (RGB is read as RGBA, the
// target's own layout, and the fourth byte dropped).
#pragma once

#include <cstdint>
#include <vector>

#include "renderers/common/camera_frame.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class RenderTargets {
 public:
  static Result<RenderTargets> Create(int width_px, int height_px);

  // Binds the geometry framebuffer and viewport for drawing the whole G-buffer
  // (with_rgb) or ids and depth only; clears what it draws to 0 and the depth buffer.
  void BeginGeometry(bool with_rgb) const;
  // Binds the output framebuffer and the packed surface texture to `unit`.
  void BeginLighting(int unit) const;
  // Reads ids and depth from the G-buffer into `frame` (resized as needed) and
  // clears frame.rgb; valid as soon as the geometry pass is drawn.
  void ReadIdsAndDepth(CameraFrame& frame) const;
  // Reads the lighting pass's RGB output into frame.rgb (resized as needed).
  void ReadRgb(CameraFrame& frame);

 private:
  int width_px_ = 0;
  int height_px_ = 0;
  std::uint32_t geometry_framebuffer_ = 0;
  std::uint32_t output_framebuffer_ = 0;
  std::uint32_t surface_ = 0, ids_ = 0, depth_ = 0;
  std::vector<std::uint8_t> rgba_;  // ReadRgb's native-format copy, reused every frame
};

}  // namespace vireloc::render
