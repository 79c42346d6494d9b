// DnnDetector: OpenCV dnn around an ONNX YOLO model; see yolo_decoder.hpp for the
// decoding steps.
#include "vireloc/dnn_detector.hpp"

#include <fstream>
#include <sstream>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "objects/yolo_decoder.hpp"

namespace vireloc {
namespace {

Status RangeError(const std::string& field, double value, const std::string& rule) {
  std::ostringstream m;
  m << "DnnDetectorOptions." << field << " = " << value << ": " << rule;
  return Status::Error(m.str());
}

// A BGR copy of the view (the network is fed RGB by blobFromImage's swapRB).
Result<cv::Mat> ToBgr(const ImageView& image) {
  if (image.empty()) return Status::Error("DnnDetector::Detect: the image is empty");
  const int channels = image.format == PixelFormat::kGray8 ? 1 : 3;
  if (image.stride_bytes < static_cast<std::size_t>(image.width_px) * channels) {
    return Status::Error("DnnDetector::Detect: stride_bytes " + std::to_string(image.stride_bytes) +
                         " is shorter than a row of " + std::to_string(image.width_px * channels));
  }
  const cv::Mat view(image.height_px, image.width_px, channels == 1 ? CV_8UC1 : CV_8UC3,
                     const_cast<std::uint8_t*>(image.data), image.stride_bytes);
  cv::Mat bgr;
  switch (image.format) {
    case PixelFormat::kGray8: cv::cvtColor(view, bgr, cv::COLOR_GRAY2BGR); break;
    case PixelFormat::kRgb8: cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR); break;
    case PixelFormat::kBgr8: bgr = view.clone(); break;
  }
  return bgr;
}

}  // namespace

Status Validate(const DnnDetectorOptions& o) {
  if (o.input_width_px < 8 || o.input_width_px > 4096)
    return RangeError("input_width_px", o.input_width_px, "must be in [8, 4096]");
  if (o.input_height_px < 8 || o.input_height_px > 4096)
    return RangeError("input_height_px", o.input_height_px, "must be in [8, 4096]");
  if (!(o.confidence_threshold >= 0 && o.confidence_threshold <= 1))
    return RangeError("confidence_threshold", o.confidence_threshold, "must be in [0, 1]");
  if (!(o.nms_iou_threshold > 0 && o.nms_iou_threshold <= 1))
    return RangeError("nms_iou_threshold", o.nms_iou_threshold, "must be in (0, 1]");
  if (o.max_detections < 1) return RangeError("max_detections", o.max_detections, "must be >= 1");
  return Status::Ok();
}

struct DnnDetector::Impl {
  DnnDetectorOptions options;
  std::vector<std::string> labels;
  cv::dnn::Net net;
};

Result<std::unique_ptr<DnnDetector>> DnnDetector::Create(const DnnDetectorOptions& options) {
  if (Status s = Validate(options); !s) return s;
  auto labels = internal::ReadLabels(options.labels_path);
  if (!labels.ok()) return labels.status();
  if (!std::ifstream(options.model_path)) {
    return Status::Error(options.model_path + ": cannot open the ONNX model");
  }
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->labels = std::move(*labels);
  try {
    impl->net = cv::dnn::readNetFromONNX(options.model_path);
  } catch (const cv::Exception& e) {
    return Status::Error(options.model_path + ": OpenCV cannot read the ONNX model: " + e.what());
  }
  if (impl->net.empty()) return Status::Error(options.model_path + ": the ONNX model is empty");
  impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  return std::unique_ptr<DnnDetector>(new DnnDetector(std::move(impl)));
}

DnnDetector::DnnDetector(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DnnDetector::~DnnDetector() = default;

const std::vector<std::string>& DnnDetector::labels() const { return impl_->labels; }

Result<std::vector<Detection>> DnnDetector::Detect(const ImageView& image, int camera_id,
                                                   double timestamp_s) {
  const DnnDetectorOptions& o = impl_->options;
  auto bgr = ToBgr(image);
  if (!bgr.ok()) return bgr.status();
  const internal::Letterbox l =
      internal::ComputeLetterbox(image.width_px, image.height_px, o.input_width_px, o.input_height_px);
  // Letterbox: resize keeping the aspect, pad with YOLO's customary grey (114).
  cv::Mat resized, padded;
  cv::resize(*bgr, resized, cv::Size(l.resized_width_px, l.resized_height_px), 0, 0, cv::INTER_LINEAR);
  cv::copyMakeBorder(resized, padded, l.pad_y_px, o.input_height_px - l.resized_height_px - l.pad_y_px,
                     l.pad_x_px, o.input_width_px - l.resized_width_px - l.pad_x_px,
                     cv::BORDER_CONSTANT, cv::Scalar(114, 114, 114));
  cv::Mat output;
  try {
    impl_->net.setInput(cv::dnn::blobFromImage(padded, 1.0 / 255.0, cv::Size(), cv::Scalar(), true, false));
    output = impl_->net.forward();
  } catch (const cv::Exception& e) {
    return Status::Error(o.model_path + ": inference failed: " + e.what());
  }
  // [1, a, b] or [a, b]: drop the batch dimension.
  if (!(output.dims == 2 || (output.dims == 3 && output.size[0] == 1)) || output.type() != CV_32F) {
    return Status::Error(o.model_path + ": output must be a float [1, a, b] tensor");
  }
  const int rows = output.size[output.dims - 2], cols = output.size[output.dims - 1];
  auto raw = internal::DecodeYoloOutput(output.ptr<float>(), rows, cols,
                                        static_cast<int>(impl_->labels.size()), o.layout,
                                        o.confidence_threshold);
  if (!raw.ok()) return Status::Error(o.model_path + ": " + raw.message());
  std::vector<Detection> out;
  for (const internal::RawDetection& r : internal::ClasswiseNms(*raw, o.nms_iou_threshold, o.max_detections)) {
    const BoxPx box = internal::UndoLetterbox(r.box, l, image.width_px, image.height_px);
    if (!box.valid()) continue;
    out.push_back(Detection{impl_->labels[r.class_index], box, r.confidence, camera_id, timestamp_s});
  }
  return out;
}

}  // namespace vireloc
