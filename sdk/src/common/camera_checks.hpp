// The input checks the Mapper and the Relocalizer make on every camera they are handed.
#pragma once

#include <cmath>
#include <string>

#include "vireloc/relocalizer.hpp"

namespace vireloc::internal {

// "camera 3 (front)" for messages.
inline std::string CameraName(const CameraImage& view) {
  return "camera " + std::to_string(view.camera.camera_id) +
         (view.camera.name.empty() ? "" : " (" + view.camera.name + ")");
}

// Whether the intrinsics give a pinhole at all (a camera handed over without them has
// zeros): geometry from its pixels needs one.
inline bool HasPinhole(const CameraIntrinsics& k) {
  return k.fx_px > 0 && k.fy_px > 0 && std::isfinite(k.fx_px) && std::isfinite(k.fy_px) &&
         std::isfinite(k.cx_px) && std::isfinite(k.cy_px);
}

// A finite mounting; with `needs_image` a non-empty image; an image whose size differs
// from the intrinsics (when they give one) is an error. Messages name the camera.
inline Status CheckCameraImage(const CameraImage& view, bool needs_image) {
  const std::string name = CameraName(view);
  if (!view.camera.X_BC.matrix().allFinite()) return Status::Error(name + ": X_BC is not finite");
  if (needs_image && view.image.empty()) return Status::Error(name + ": empty image");
  const CameraIntrinsics& k = view.camera.intrinsics;
  if (!view.image.empty() && k.width_px > 0 &&
      (k.width_px != view.image.width_px || k.height_px != view.image.height_px)) {
    return Status::Error(name + ": image is " + std::to_string(view.image.width_px) + "x" +
                         std::to_string(view.image.height_px) + " px, its intrinsics say " +
                         std::to_string(k.width_px) + "x" + std::to_string(k.height_px));
  }
  return Status::Ok();
}

}  // namespace vireloc::internal
