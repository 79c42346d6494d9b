// Object detections: what a detector (a YOLO network on the robot, or the simulator's
// detector) reports for one image. Boxes are in pixels of the image they came from,
// with pixel (0, 0) the centre of the top-left pixel, so a box covering pixel columns
// i0..i1 spans x in [i0 - 0.5, i1 + 0.5].
#pragma once

#include <algorithm>
#include <string>

namespace vireloc {

// An axis-aligned box in pixels. Valid when x_max > x_min and y_max > y_min.
struct BoxPx {
  double x_min_px = 0, y_min_px = 0, x_max_px = 0, y_max_px = 0;

  double width_px() const { return x_max_px - x_min_px; }
  double height_px() const { return y_max_px - y_min_px; }
  double center_x_px() const { return 0.5 * (x_min_px + x_max_px); }
  double center_y_px() const { return 0.5 * (y_min_px + y_max_px); }
  double area_px2() const { return valid() ? width_px() * height_px() : 0.0; }
  bool valid() const { return x_max_px > x_min_px && y_max_px > y_min_px; }
};

// Intersection over union of two boxes, in [0, 1]; 0 when either is invalid.
inline double IoU(const BoxPx& a, const BoxPx& b) {
  const double w = std::min(a.x_max_px, b.x_max_px) - std::max(a.x_min_px, b.x_min_px);
  const double h = std::min(a.y_max_px, b.y_max_px) - std::max(a.y_min_px, b.y_min_px);
  if (w <= 0 || h <= 0 || !a.valid() || !b.valid()) return 0.0;
  const double inter = w * h;
  return inter / (a.area_px2() + b.area_px2() - inter);
}

// `box` clipped to an image of width x height pixels (edges at -0.5 and size - 0.5).
inline BoxPx ClipToImage(const BoxPx& box, int width_px, int height_px) {
  BoxPx c;
  c.x_min_px = std::clamp(box.x_min_px, -0.5, width_px - 0.5);
  c.x_max_px = std::clamp(box.x_max_px, -0.5, width_px - 0.5);
  c.y_min_px = std::clamp(box.y_min_px, -0.5, height_px - 0.5);
  c.y_max_px = std::clamp(box.y_max_px, -0.5, height_px - 0.5);
  return c;
}

// One detected object in one image.
struct Detection {
  std::string label;        // semantic class name, e.g. "chair"
  BoxPx box;                // in the pixels of camera `camera_id`
  double confidence = 0.0;  // in [0, 1]
  int camera_id = 0;        // the CameraInfo::camera_id of the image
  double timestamp_s = 0.0; // the image's capture time
};

}  // namespace vireloc
