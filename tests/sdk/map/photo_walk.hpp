// Test helper: a "walk" past a real photograph standing in for a wall. A view at
// position x_m along the wall is a 640x480 crop of the photo, optionally rotated,
// scaled and re-lit to imitate a second pass that is slightly off the first. Real
// photographs from /usr/share/wallpapers (allowed for tests; never used to train the
// vocabulary) make the features realistic without the simulator.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"

namespace vireloc::testing {

// The largest landscape image of a wallpaper package (files are named WxH.ext).
inline std::string WallpaperPath(const std::string& name) {
  const std::string folder = "/usr/share/wallpapers/" + name + "/contents/images";
  std::string best;
  long best_pixels = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    int w = 0, h = 0;
    if (std::sscanf(entry.path().filename().c_str(), "%dx%d", &w, &h) == 2 && w > h &&
        long(w) * h > best_pixels) {
      best_pixels = long(w) * h;
      best = entry.path().string();
    }
  }
  return best;
}

struct ViewChange {
  double rotation_deg = 0;
  double scale = 1.0;
  double brightness = 0;  // added to every pixel
  double noise_sigma = 0; // Gaussian pixel noise
  unsigned seed = 1;
};

class PhotoWalk {
 public:
  static constexpr int kWidthPx = 640;
  static constexpr int kHeightPx = 480;
  static constexpr double kPixelsPerMetre = 200.0;

  explicit PhotoWalk(const std::string& wallpaper) {
    cv::Mat photo = cv::imread(WallpaperPath(wallpaper), cv::IMREAD_GRAYSCALE);
    if (photo.empty()) throw std::runtime_error("cannot read " + WallpaperPath(wallpaper));
    // Same height for every photo so walks have comparable lengths.
    const double s = 1000.0 / photo.rows;
    cv::resize(photo, photo_, cv::Size(), s, s, cv::INTER_AREA);
  }

  // Longest walk along this photo, in metres.
  double length_m() const { return (photo_.cols - kWidthPx - 80) / kPixelsPerMetre; }

  // The robot pose at x_m: driving along W's x axis at lateral offset y_m.
  static Pose PoseAt(double x_m, double y_m = 0.0) { return PlanarPose(x_m, y_m, 0.0); }

  // The grey view at position x_m (in [0, length_m()]).
  cv::Mat ViewAt(double x_m, const ViewChange& change = {}) const {
    const double cx = 40 + kWidthPx / 2.0 + x_m * kPixelsPerMetre;
    const double cy = photo_.rows / 2.0;
    cv::Mat M = cv::getRotationMatrix2D(cv::Point2f(cx, cy), change.rotation_deg, change.scale);
    M.at<double>(0, 2) += kWidthPx / 2.0 - cx;
    M.at<double>(1, 2) += kHeightPx / 2.0 - cy;
    cv::Mat view;
    cv::warpAffine(photo_, view, M, cv::Size(kWidthPx, kHeightPx), cv::INTER_LINEAR,
                   cv::BORDER_REFLECT);
    if (change.brightness != 0 || change.noise_sigma > 0) {
      cv::Mat noisy(view.size(), CV_32F);
      cv::RNG rng(change.seed);
      rng.fill(noisy, cv::RNG::NORMAL, change.brightness, std::max(1e-9, change.noise_sigma));
      cv::Mat as_float;
      view.convertTo(as_float, CV_32F);
      as_float += noisy;
      as_float.convertTo(view, CV_8U);  // saturates
    }
    return view;
  }

 private:
  cv::Mat photo_;
};

inline ImageView View(const cv::Mat& gray) {
  ImageView view;
  view.width_px = gray.cols;
  view.height_px = gray.rows;
  view.stride_bytes = gray.step[0];
  view.format = PixelFormat::kGray8;
  view.data = gray.data;
  return view;
}

}  // namespace vireloc::testing
