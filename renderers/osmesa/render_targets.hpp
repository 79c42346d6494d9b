// The camera's framebuffer: RGBA8 colour, R32UI instance id and R32F depth_m as
// three colour attachments of one framebuffer object (written by one geometry pass),
// plus a float depth buffer for the depth test. Reads them back straight into a
// CameraFrame: GL's first row is the image top because the projection flips y.
#pragma once

#include <cstdint>

#include "renderers/common/camera_frame.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class RenderTargets {
 public:
  static Result<RenderTargets> Create(int width_px, int height_px);

  // Binds the framebuffer and viewport for drawing all three targets (with_rgb) or
  // ids and depth only; clears ids and depth to 0 and the depth buffer to 1.
  void BeginFrame(bool with_rgb) const;
  // Reads the targets drawn into `frame` (resized as needed).
  void ReadBack(bool with_rgb, CameraFrame& frame) const;

 private:
  int width_px_ = 0;
  int height_px_ = 0;
  std::uint32_t framebuffer_ = 0;
};

}  // namespace vireloc::render
