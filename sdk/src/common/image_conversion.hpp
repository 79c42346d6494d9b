// Bridges the public ImageView to OpenCV inside the SDK (OpenCV never appears in
// public headers).
#pragma once

#include <opencv2/core.hpp>

#include "vireloc/image.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

// An 8-bit grey copy of the view. Fails on an empty view or a stride shorter than a row.
Result<cv::Mat> ToGray(const ImageView& image);

// Wraps a cv::Mat (CV_8UC1 grey or CV_8UC3 BGR) as a view; the Mat must outlive it.
ImageView ViewOf(const cv::Mat& image);

}  // namespace vireloc::internal
