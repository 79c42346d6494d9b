// The interface an object detector implements: one image in, labelled boxes out.
// The SDK ships DnnDetector (an ONNX YOLO model through OpenCV's dnn module); a robot
// may plug in its own (a TensorRT engine, say) by implementing this interface.
#pragma once

#include <vector>

#include "vireloc/detection.hpp"
#include "vireloc/image.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

class ObjectDetector {
 public:
  virtual ~ObjectDetector() = default;

  // Detects objects in `image` (kept alive by the caller during the call). Every
  // returned Detection carries `camera_id` and `timestamp_s`. An image without
  // objects gives an empty vector; a bad image (empty, unsupported format) an error.
  // Implementations state their own thread-safety; DnnDetector's is not thread-safe.
  virtual Result<std::vector<Detection>> Detect(const ImageView& image, int camera_id,
                                                double timestamp_s) = 0;
};

}  // namespace vireloc
