#include "common/pixel_undistortion.hpp"

#include <algorithm>
#include <opencv2/calib3d.hpp>

namespace vireloc::internal {
namespace {

cv::Matx33d CameraMatrix(const CameraIntrinsics& k) {
  return {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1};
}

// `to_pixels`: the output in the pinhole's pixels; else normalized coordinates.
std::vector<Eigen::Vector2d> Undistort(const std::vector<Eigen::Vector2d>& pixels,
                                       const CameraIntrinsics& k, bool to_pixels) {
  if (pixels.empty()) return {};
  std::vector<cv::Point2d> in, out;
  in.reserve(pixels.size());
  for (const Eigen::Vector2d& p : pixels) in.emplace_back(p.x(), p.y());
  const cv::Matx33d K = CameraMatrix(k);
  const cv::Mat P = to_pixels ? cv::Mat(K) : cv::Mat();
  if (k.distortion_model == DistortionModel::kEquidistant) {
    const cv::Vec4d D(k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3]);
    cv::fisheye::undistortPoints(in, out, K, D, cv::noArray(), P);
  } else {
    const int count = k.distortion_model == DistortionModel::kRationalPolynomial ? 8 : 5;
    const std::vector<double> D(k.distortion.begin(), k.distortion.begin() + count);
    // Iterative, as OpenCV's default; enough for the distortions of real lenses.
    cv::undistortPoints(in, out, K, D, cv::noArray(), P);
  }
  std::vector<Eigen::Vector2d> result;
  result.reserve(out.size());
  for (const cv::Point2d& p : out) result.emplace_back(p.x, p.y);
  return result;
}

}  // namespace

bool HasDistortion(const CameraIntrinsics& intrinsics) {
  // A fisheye is never a pinhole, even with all coefficients zero (theta_d = theta).
  if (intrinsics.distortion_model == DistortionModel::kEquidistant) return true;
  return std::any_of(intrinsics.distortion.begin(), intrinsics.distortion.end(),
                     [](double c) { return c != 0.0; });
}

std::vector<Eigen::Vector2d> UndistortToPinholePixels(const std::vector<Eigen::Vector2d>& pixels,
                                                      const CameraIntrinsics& intrinsics) {
  if (!HasDistortion(intrinsics)) return pixels;
  return Undistort(pixels, intrinsics, true);
}

std::vector<Eigen::Vector2d> UndistortToNormalized(const std::vector<Eigen::Vector2d>& pixels,
                                                   const CameraIntrinsics& k) {
  if (HasDistortion(k)) return Undistort(pixels, k, false);
  std::vector<Eigen::Vector2d> out;
  out.reserve(pixels.size());
  for (const Eigen::Vector2d& p : pixels)
    out.emplace_back((p.x() - k.cx_px) / k.fx_px, (p.y() - k.cy_px) / k.fy_px);
  return out;
}

std::vector<Eigen::Vector2d> UndistortToNormalized(const std::vector<Keypoint>& keypoints,
                                                   const CameraIntrinsics& intrinsics) {
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(keypoints.size());
  for (const Keypoint& k : keypoints) pixels.emplace_back(k.x_px, k.y_px);
  return UndistortToNormalized(pixels, intrinsics);
}

}  // namespace vireloc::internal
