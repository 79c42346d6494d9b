// ORB extraction with OpenCV, converted to the SDK's compact types at once so no
// cv:: type leaves this file.
#include <cstring>
#include <opencv2/features2d.hpp>

#include "common/image_conversion.hpp"
#include "vireloc/orb_features.hpp"

namespace vireloc {

Status ValidateOrbOptions(const OrbOptions& options) {
  auto range = [](const char* field, double value, double lo, double hi) {
    return Status::Error(std::string("orb.") + field + " = " + std::to_string(value) +
                         ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  if (options.feature_count < 1 || options.feature_count > 100000) {
    return range("feature_count", options.feature_count, 1, 100000);
  }
  if (!(options.scale_factor > 1.0 && options.scale_factor <= 2.0)) {
    return Status::Error("orb.scale_factor = " + std::to_string(options.scale_factor) +
                         ": must be in (1, 2]");
  }
  if (options.pyramid_levels < 1 || options.pyramid_levels > 16) {
    return range("pyramid_levels", options.pyramid_levels, 1, 16);
  }
  if (options.fast_threshold < 1 || options.fast_threshold > 255) {
    return range("fast_threshold", options.fast_threshold, 1, 255);
  }
  if (options.edge_threshold_px < 1 || options.edge_threshold_px > 255) {
    return range("edge_threshold_px", options.edge_threshold_px, 1, 255);
  }
  return Status::Ok();
}

Result<OrbFeatures> ExtractOrbFeatures(const ImageView& image, const OrbOptions& options) {
  if (Status s = ValidateOrbOptions(options); !s.ok()) return s;
  Result<cv::Mat> gray = internal::ToGray(image);
  if (!gray.ok()) return gray.status();
  // The standard 31 px descriptor patch; OpenCV pads each pyramid level by at least
  // half a patch, so an edge threshold below 31 stays safe.
  constexpr int kPatchPx = 31;
  cv::Ptr<cv::ORB> orb = cv::ORB::create(options.feature_count,
                                         static_cast<float>(options.scale_factor),
                                         options.pyramid_levels, options.edge_threshold_px, 0, 2,
                                         cv::ORB::HARRIS_SCORE, kPatchPx, options.fast_threshold);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  try {
    orb->detectAndCompute(*gray, cv::noArray(), keypoints, descriptors);
  } catch (const cv::Exception& e) {
    return Status::Error(std::string("ORB extraction failed: ") + e.what());
  }
  OrbFeatures features;
  if (descriptors.empty()) return features;
  features.keypoints.reserve(keypoints.size());
  features.descriptors.resize(keypoints.size());
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    const cv::KeyPoint& k = keypoints[i];
    features.keypoints.push_back({k.pt.x, k.pt.y, k.angle, k.octave});
    std::memcpy(features.descriptors[i].data(), descriptors.ptr<std::uint8_t>(static_cast<int>(i)),
                sizeof(OrbDescriptor));
  }
  return features;
}

}  // namespace vireloc
