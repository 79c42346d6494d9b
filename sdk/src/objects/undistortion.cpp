#include "objects/undistortion.hpp"

#include "common/pixel_undistortion.hpp"

namespace vireloc::internal {

BoxPx UndistortBox(const BoxPx& box, const CameraIntrinsics& intrinsics) {
  if (!HasDistortion(intrinsics) || !box.valid()) return box;
  // Each edge at its midpoint: where a compact object touches its box, as near as one
  // can say without the object's outline. (The bounds of the whole undistorted edges
  // overshoot: on the ten-object test room they cost 2.5-2.8 cm of pose error, the
  // midpoints 1.2-1.3 mm.)
  const std::vector<Eigen::Vector2d> edges =
      UndistortToPinholePixels({{box.x_min_px, box.center_y_px()},
                                {box.center_x_px(), box.y_min_px},
                                {box.x_max_px, box.center_y_px()},
                                {box.center_x_px(), box.y_max_px}},
                               intrinsics);
  return BoxPx{edges[0].x(), edges[1].y(), edges[2].x(), edges[3].y()};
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

bool DistortionModelFromString(const std::string& name, DistortionModel* model) {
  for (DistortionModel known : {DistortionModel::kPlumbBob, DistortionModel::kRationalPolynomial,
                                DistortionModel::kEquidistant}) {
    if (name == ToString(known)) {
      *model = known;
      return true;
    }
  }
  return false;
}

int DistortionCoefficientCount(DistortionModel model) {
  switch (model) {
    case DistortionModel::kPlumbBob:
      return 5;
    case DistortionModel::kRationalPolynomial:
      return 8;
    case DistortionModel::kEquidistant:
      return 4;
  }
  return 0;
}

}  // namespace vireloc
