// The boundary between rendered camera frames and what the SDK is handed: an
// ImageView of the RGB buffer (no copy), the frame kept alive by the caller.
#pragma once

#include "renderers/common/camera_frame.hpp"
#include "vireloc/image.hpp"

namespace vireloc::sim {

inline ImageView RgbView(const render::CameraFrame& frame) {
  ImageView view;
  view.width_px = frame.width_px;
  view.height_px = frame.height_px;
  view.stride_bytes = static_cast<std::size_t>(frame.width_px) * 3;
  view.format = PixelFormat::kRgb8;
  view.data = frame.rgb.empty() ? nullptr : frame.rgb.data();
  return view;
}

}  // namespace vireloc::sim
