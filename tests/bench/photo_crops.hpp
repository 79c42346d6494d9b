// Distinct keyframe images for the points bench: seeded 640x480 crops of real
// photographs at varying position, scale and small rotation, and queries that see the
// same place again (a small shift, scale and rotation off a keyframe's crop, re-lit,
// with pixel noise). A crop is a rotated rectangle in the photo, so how much two crops
// see of the same place is the IoU of their rectangles, which gives the ground truth
// of a query: the keyframe whose crop overlaps it most.
//
// The photos are /usr/share/wallpapers (never used to train the vocabulary, which
// is trained on /usr/share/backgrounds/mate and opencv-doc's images: training images
// in the database would flatter the BoW stage).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "../sdk/map/photo_walk.hpp"

namespace vireloc::bench {

constexpr int kCropWidthPx = 640;
constexpr int kCropHeightPx = 480;

struct Photo {
  std::string name;
  cv::Mat gray;  // full resolution
};

// One view: the photo pixels a 640x480 image shows. The crop's window is
// (640 x 480) * scale photo pixels around (centre_x_px, centre_y_px), turned by
// rotation_deg; scale > 1 sees more of the photo, as a camera farther away does.
struct Crop {
  int photo = 0;
  double centre_x_px = 0, centre_y_px = 0;
  double scale = 1.0;
  double rotation_deg = 0;
};

// Re-lighting and sensor noise of a second pass past the same place.
struct Relight {
  double brightness = 0;
  double noise_sigma = 0;
  unsigned seed = 1;
};

// Every wallpaper package's largest landscape image, in grey, sorted by name.
inline std::vector<Photo> LoadWallpapers() {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/usr/share/wallpapers", error)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  std::vector<Photo> photos;
  for (const std::string& name : names) {
    const std::string path = testing::WallpaperPath(name);
    if (path.empty()) continue;
    cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (gray.cols >= 2 * kCropWidthPx && gray.rows >= 2 * kCropHeightPx) {
      photos.push_back({name, gray});
    }
  }
  return photos;
}

// The affine map from photo pixels to crop pixels.
inline cv::Mat CropFromPhoto(const Crop& crop) {
  const cv::Point2f centre(static_cast<float>(crop.centre_x_px),
                           static_cast<float>(crop.centre_y_px));
  cv::Mat M = cv::getRotationMatrix2D(centre, crop.rotation_deg, 1.0 / crop.scale);
  M.at<double>(0, 2) += kCropWidthPx / 2.0 - crop.centre_x_px;
  M.at<double>(1, 2) += kCropHeightPx / 2.0 - crop.centre_y_px;
  return M;
}

// The crop's corners in photo pixels, in order around the rectangle.
inline std::array<cv::Point2f, 4> Corners(const Crop& crop) {
  cv::Mat photo_from_crop;
  cv::invertAffineTransform(CropFromPhoto(crop), photo_from_crop);
  const cv::Matx23d M(photo_from_crop);
  std::array<cv::Point2f, 4> corners;
  const double u[4] = {0, kCropWidthPx, kCropWidthPx, 0};
  const double v[4] = {0, 0, kCropHeightPx, kCropHeightPx};
  for (int i = 0; i < 4; ++i) {
    corners[i] = cv::Point2f(static_cast<float>(M(0, 0) * u[i] + M(0, 1) * v[i] + M(0, 2)),
                             static_cast<float>(M(1, 0) * u[i] + M(1, 1) * v[i] + M(1, 2)));
  }
  return corners;
}

inline bool InsidePhoto(const Crop& crop, const Photo& photo) {
  for (const cv::Point2f& p : Corners(crop)) {
    if (p.x < 1 || p.y < 1 || p.x > photo.gray.cols - 2 || p.y > photo.gray.rows - 2) return false;
  }
  return true;
}

// The 640x480 grey image the crop shows.
inline cv::Mat RenderCrop(const Photo& photo, const Crop& crop, const Relight& relight = {}) {
  cv::Mat view;
  cv::warpAffine(photo.gray, view, CropFromPhoto(crop), cv::Size(kCropWidthPx, kCropHeightPx),
                 cv::INTER_LINEAR, cv::BORDER_REFLECT);
  if (relight.brightness == 0 && relight.noise_sigma <= 0) return view;
  cv::Mat noise(view.size(), CV_32F);
  cv::RNG rng(relight.seed);
  rng.fill(noise, cv::RNG::NORMAL, relight.brightness, std::max(1e-9, relight.noise_sigma));
  cv::Mat as_float;
  view.convertTo(as_float, CV_32F);
  as_float += noise;
  as_float.convertTo(view, CV_8U);  // saturates
  return view;
}

// Intersection over union of two crops' rectangles (0 for different photos).
inline double CropIou(const Crop& a, const Crop& b) {
  if (a.photo != b.photo) return 0.0;
  // Why the circle test first: most pairs are far apart and the polygon clip is slow.
  const double reach = 0.5 * std::hypot(kCropWidthPx, kCropHeightPx) * (a.scale + b.scale);
  if (std::hypot(a.centre_x_px - b.centre_x_px, a.centre_y_px - b.centre_y_px) >= reach) {
    return 0.0;
  }
  const std::array<cv::Point2f, 4> pa = Corners(a), pb = Corners(b);
  std::vector<cv::Point2f> overlap;
  const double both =
      cv::intersectConvexConvex(std::vector<cv::Point2f>(pa.begin(), pa.end()),
                                std::vector<cv::Point2f>(pb.begin(), pb.end()), overlap, true);
  const double area_a = a.scale * a.scale * kCropWidthPx * kCropHeightPx;
  const double area_b = b.scale * b.scale * kCropWidthPx * kCropHeightPx;
  return both <= 0 ? 0.0 : both / (area_a + area_b - both);
}

// A crop anywhere in `photo_index`'s photo: uniform position, log-uniform scale in
// [min_scale, max_scale], rotation uniform in +-max_rotation_deg; inside the photo.
inline Crop RandomCrop(const std::vector<Photo>& photos, int photo_index, std::mt19937_64* rng,
                       double min_scale = 0.7, double max_scale = 1.5,
                       double max_rotation_deg = 10.0) {
  const Photo& photo = photos[photo_index];
  std::uniform_real_distribution<double> x(0, photo.gray.cols), y(0, photo.gray.rows);
  std::uniform_real_distribution<double> log_scale(std::log(min_scale), std::log(max_scale));
  std::uniform_real_distribution<double> rotation(-max_rotation_deg, max_rotation_deg);
  for (;;) {
    const Crop crop{photo_index, x(*rng), y(*rng), std::exp(log_scale(*rng)), rotation(*rng)};
    if (InsidePhoto(crop, photo)) return crop;
  }
}

// The same place seen again: the keyframe's crop shifted by up to +-10 % of its
// window, scaled by [0.9, 1.1] and turned by up to +-5 deg (inside the photo).
inline Crop RevisitCrop(const std::vector<Photo>& photos, const Crop& keyframe,
                        std::mt19937_64* rng) {
  std::uniform_real_distribution<double> shift(-0.1, 0.1), scale(0.9, 1.1), turn(-5.0, 5.0);
  for (;;) {
    Crop crop = keyframe;
    crop.centre_x_px += shift(*rng) * kCropWidthPx * keyframe.scale;
    crop.centre_y_px += shift(*rng) * kCropHeightPx * keyframe.scale;
    crop.scale *= scale(*rng);
    crop.rotation_deg += turn(*rng);
    if (InsidePhoto(crop, photos[crop.photo])) return crop;
  }
}

}  // namespace vireloc::bench
