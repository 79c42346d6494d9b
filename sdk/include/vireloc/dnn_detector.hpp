// DnnDetector: a YOLO-style ONNX detector run through OpenCV's dnn module.
// Pre-processing letterboxes the image into the network input (aspect kept, grey
// padding); post-processing decodes YOLOv5 ([1, N, 5 + classes]: cx, cy, w, h,
// objectness, class scores) or YOLOv8 ([1, 4 + classes, N]: cx, cy, w, h, class
// scores) outputs, keeps boxes above a confidence, runs non-maximum suppression per
// class and maps boxes back to the original image. Weights are not shipped.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vireloc/object_detector.hpp"

namespace vireloc {

enum class YoloLayout {
  kAuto,    // v8 when the output is [1, 4 + classes, N] with N > 4 + classes, else v5
  kYoloV5,  // [1, N, 5 + classes]
  kYoloV8,  // [1, 4 + classes, N]
};

struct DnnDetectorOptions {
  std::string model_path;   // ONNX file
  std::string labels_path;  // text file, one class name per line, in class order
  int input_width_px = 640;
  int input_height_px = 640;
  YoloLayout layout = YoloLayout::kAuto;
  double confidence_threshold = 0.25;  // on objectness * class score (v5) or class score (v8)
  double nms_iou_threshold = 0.45;     // boxes of one class overlapping more are suppressed
  int max_detections = 100;            // after NMS, highest confidence first
};

// Checks ranges only (files are checked by Create); message names field, value, rule.
Status Validate(const DnnDetectorOptions& options);

class DnnDetector : public ObjectDetector {
 public:
  // Loads the model and the labels. Errors name the file and what is wrong with it.
  static Result<std::unique_ptr<DnnDetector>> Create(const DnnDetectorOptions& options);
  ~DnnDetector() override;

  // Accepts kGray8, kRgb8 and kBgr8 images. Not thread-safe (the network is stateful).
  Result<std::vector<Detection>> Detect(const ImageView& image, int camera_id,
                                        double timestamp_s) override;

  const std::vector<std::string>& labels() const;

 private:
  struct Impl;
  explicit DnnDetector(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc
