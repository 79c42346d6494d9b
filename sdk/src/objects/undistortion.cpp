#include "objects/undistortion.hpp"

#include <algorithm>
#include <opencv2/calib3d.hpp>

namespace vireloc::internal {
namespace {

cv::Matx33d CameraMatrix(const CameraIntrinsics& k) {
  return {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1};
}

std::vector<cv::Point2d> Undistort(const std::vector<cv::Point2d>& pixels,
                                   const CameraIntrinsics& k) {
  std::vector<cv::Point2d> out;
  const cv::Matx33d K = CameraMatrix(k);
  if (k.distortion_model == DistortionModel::kEquidistant) {
    const cv::Vec4d D(k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3]);
    cv::fisheye::undistortPoints(pixels, out, K, D, cv::noArray(), K);
  } else {
    const int count = k.distortion_model == DistortionModel::kRationalPolynomial ? 8 : 5;
    const std::vector<double> D(k.distortion.begin(), k.distortion.begin() + count);
    // Iterative, as OpenCV's default; enough for the distortions of real lenses.
    cv::undistortPoints(pixels, out, K, D, cv::noArray(), K);
  }
  return out;
}

}  // namespace

bool HasDistortion(const CameraIntrinsics& intrinsics) {
  // A fisheye is never a pinhole, even with all coefficients zero (theta_d = theta).
  if (intrinsics.distortion_model == DistortionModel::kEquidistant) return true;
  return std::any_of(intrinsics.distortion.begin(), intrinsics.distortion.end(),
                     [](double c) { return c != 0.0; });
}

BoxPx UndistortBox(const BoxPx& box, const CameraIntrinsics& intrinsics) {
  if (!HasDistortion(intrinsics) || !box.valid()) return box;
  // Each edge at its midpoint: where a compact object touches its box, as near as one
  // can say without the object's outline. (The bounds of the whole undistorted edges
  // overshoot: on the ten-object test room they cost 2.5-2.8 cm of pose error, the
  // midpoints 1.2-1.3 mm.)
  const std::vector<cv::Point2d> edges = Undistort({{box.x_min_px, box.center_y_px()},
                                                    {box.center_x_px(), box.y_min_px},
                                                    {box.x_max_px, box.center_y_px()},
                                                    {box.center_x_px(), box.y_max_px}},
                                                   intrinsics);
  return BoxPx{edges[0].x, edges[1].y, edges[2].x, edges[3].y};
}

void UndistortDetections(const CameraIntrinsics& intrinsics, double border_margin_px,
                         std::vector<Detection>* detections, std::vector<EdgeMask>* border_uncut) {
  if (border_uncut) border_uncut->clear();
  for (Detection& detection : *detections) {
    if (border_uncut) {
      border_uncut->push_back(
          UncutEdges(detection.box, intrinsics.width_px, intrinsics.height_px, border_margin_px));
    }
    detection.box = UndistortBox(detection.box, intrinsics);
  }
}

}  // namespace vireloc::internal

namespace vireloc {

const char* ToString(DistortionModel model) {
  switch (model) {
    case DistortionModel::kPlumbBob:
      return "plumb_bob";
    case DistortionModel::kRationalPolynomial:
      return "rational_polynomial";
    case DistortionModel::kEquidistant:
      return "equidistant";
  }
  return "unknown";
}

}  // namespace vireloc
