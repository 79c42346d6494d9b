// What a stored keypoint may hold. Keypoints reach the SDK from files and from callers
// of VisualMap::AddKeyframe, not only from its own extractor, and the matcher bins
// their angles: a NaN or -1000 degrees would index outside its histogram.
#pragma once

#include <cmath>
#include <string>

#include "vireloc/orb_features.hpp"

namespace vireloc::internal {

// Empty when `k` is valid; otherwise which field breaks which rule.
inline std::string InvalidKeypoint(const Keypoint& k) {
  if (!std::isfinite(k.x_px) || !std::isfinite(k.y_px)) return "x_px and y_px must be finite";
  // ORB's angles lie in [0, 360); -1 is OpenCV's "no orientation".
  if (!std::isfinite(k.angle_deg) || k.angle_deg < -1.0f || k.angle_deg > 360.0f) {
    return "angle_deg = " + std::to_string(k.angle_deg) + ": must be in [-1, 360]";
  }
  if (k.octave < 0 || k.octave > 31) {
    return "octave = " + std::to_string(k.octave) + ": must be in [0, 31]";
  }
  return "";
}

}  // namespace vireloc::internal
