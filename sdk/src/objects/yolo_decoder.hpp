// The pure parts of DnnDetector, separate so tests can check them without a model:
// letterbox geometry, decoding YOLOv5/v8 output tensors, and class-wise NMS.
#pragma once

#include <string>
#include <vector>

#include "vireloc/detection.hpp"
#include "vireloc/dnn_detector.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

// How an image of width x height is fitted into the network input: scaled by
// `scale` (aspect kept) and padded by pad_x/pad_y pixels on the left/top.
struct Letterbox {
  double scale = 1.0;
  int resized_width_px = 0, resized_height_px = 0;
  int pad_x_px = 0, pad_y_px = 0;
};

Letterbox ComputeLetterbox(int width_px, int height_px, int input_width_px, int input_height_px);

// A box in network-input pixels before NMS.
struct RawDetection {
  int class_index = 0;
  double confidence = 0.0;
  BoxPx box;
};

// Decodes an output of shape [rows x cols] (the batch dimension already dropped).
// v5: rows = candidates, cols = 5 + classes; v8: rows = 4 + classes, cols = candidates.
// kAuto picks the layout whose class count matches; fails naming the shape when
// neither does. Keeps candidates with confidence >= threshold.
Result<std::vector<RawDetection>> DecodeYoloOutput(const float* data, int rows, int cols,
                                                   int num_classes, YoloLayout layout,
                                                   double confidence_threshold);

// Non-maximum suppression within each class (OpenCV's NMSBoxes), then the highest
// confidences first, at most max_detections.
std::vector<RawDetection> ClasswiseNms(const std::vector<RawDetection>& detections,
                                       double iou_threshold, int max_detections);

// From network-input pixels back to the original image, clipped to it.
BoxPx UndoLetterbox(const BoxPx& box, const Letterbox& letterbox, int width_px, int height_px);

// One class name per line; blank lines at the end are ignored, blank lines in the
// middle are an error naming the file and line.
Result<std::vector<std::string>> ReadLabels(const std::string& path);

}  // namespace vireloc::internal
