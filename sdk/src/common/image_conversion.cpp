#include "common/image_conversion.hpp"

#include <opencv2/imgproc.hpp>

namespace vireloc::internal {

Result<cv::Mat> ToGray(const ImageView& image) {
  if (image.empty()) return Status::Error("image: empty (no pixels or zero size)");
  const int channels = image.format == PixelFormat::kGray8 ? 1 : 3;
  const std::size_t row_bytes = static_cast<std::size_t>(image.width_px) * channels;
  if (image.stride_bytes < row_bytes) {
    return Status::Error("image: stride_bytes = " + std::to_string(image.stride_bytes) +
                         ": must be at least width_px * channels = " + std::to_string(row_bytes));
  }
  const cv::Mat wrapped(image.height_px, image.width_px, channels == 1 ? CV_8UC1 : CV_8UC3,
                        const_cast<std::uint8_t*>(image.data), image.stride_bytes);
  cv::Mat gray;
  switch (image.format) {
    case PixelFormat::kGray8: gray = wrapped.clone(); break;
    case PixelFormat::kRgb8: cv::cvtColor(wrapped, gray, cv::COLOR_RGB2GRAY); break;
    case PixelFormat::kBgr8: cv::cvtColor(wrapped, gray, cv::COLOR_BGR2GRAY); break;
  }
  return gray;
}

ImageView ViewOf(const cv::Mat& image) {
  ImageView view;
  view.width_px = image.cols;
  view.height_px = image.rows;
  view.stride_bytes = image.step[0];
  view.format = image.channels() == 1 ? PixelFormat::kGray8 : PixelFormat::kBgr8;
  view.data = image.data;
  return view;
}

}  // namespace vireloc::internal
