// Distorted cameras: a detector boxes objects in the image the lens delivers. With the
// camera's real model (plumb_bob, rational_polynomial, equidistant) the SDK undistorts
// the boxes and relocalizes as accurately as with an ideal pinhole; told zero
// coefficients (a plain pinhole) it is measurably worse. Boxes here are the bounds of
// dense ellipsoid surface points projected by OpenCV's own camera models, independent
// of the SDK's undistortion.
#include <catch2/catch.hpp>
#include <opencv2/calib3d.hpp>

#include "objects/undistortion.hpp"
#include "synthetic_objects.hpp"
#include "vireloc/object_relocalizer.hpp"
#include "vireloc/units.hpp"

namespace vireloc {
namespace {

// Surface points of an ellipsoid on a latitude-longitude grid.
std::vector<cv::Point3d> SurfacePoints(const Ellipsoid& e) {
  std::vector<cv::Point3d> points;
  for (int i = 0; i <= 40; ++i) {
    const double lat = kPi * (i / 40.0 - 0.5);
    for (int j = 0; j < 80; ++j) {
      const double lon = 2 * kPi * j / 80.0;
      const Eigen::Vector3d u(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                              std::sin(lat));
      const Eigen::Vector3d p = e.center_W + e.R_WO * e.semi_axes_m.cwiseProduct(u);
      points.emplace_back(p.x(), p.y(), p.z());
    }
  }
  return points;
}

// The box the detector draws in the lens's image: the bounds of the projected surface.
std::vector<Detection> DetectThroughLens(const ObjectMap& map, const CameraInfo& camera,
                                         const Pose& X_WB) {
  const CameraIntrinsics& k = camera.intrinsics;
  const Pose X_CW = (X_WB * camera.X_BC).inverse();
  const Eigen::Matrix3d R_CW = X_CW.linear();
  cv::Matx33d R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = R_CW(i, j);
  }
  cv::Vec3d rvec;
  cv::Rodrigues(R, rvec);
  const cv::Vec3d tvec(X_CW.translation().x(), X_CW.translation().y(), X_CW.translation().z());
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  std::vector<Detection> out;
  for (const MapObject& o : map.objects()) {
    std::vector<cv::Point3d> points;
    for (const cv::Point3d& p_W : SurfacePoints(o.ellipsoid)) {
      const Eigen::Vector3d p_C = X_CW * Eigen::Vector3d(p_W.x, p_W.y, p_W.z);
      if (p_C.z() > 0.2) points.push_back(p_W);
    }
    if (points.size() < 100) continue;  // behind the camera
    std::vector<cv::Point2d> pixels;
    if (k.distortion_model == DistortionModel::kEquidistant) {
      const cv::Vec4d D(k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3]);
      cv::fisheye::projectPoints(points, pixels, rvec, tvec, K, D);
    } else {
      const std::vector<double> D(k.distortion.begin(), k.distortion.end());
      cv::projectPoints(points, rvec, tvec, K, D, pixels);
    }
    BoxPx box{1e9, 1e9, -1e9, -1e9};
    for (const cv::Point2d& p : pixels) {
      box = {std::min(box.x_min_px, p.x), std::min(box.y_min_px, p.y), std::max(box.x_max_px, p.x),
             std::max(box.y_max_px, p.y)};
    }
    box = ClipToImage(box, k.width_px, k.height_px);
    if (box.width_px() < 8 || box.height_px() < 8) continue;
    out.push_back(Detection{o.label, box, 0.9, camera.camera_id, 1.0});
  }
  return out;
}

// Mean position error of the best hypothesis over the queries; a miss counts 10 m.
double MeanErrorM(const ObjectMap& map, const CameraInfo& lens, const CameraInfo& told) {
  auto relocalizer = ObjectRelocalizer::Create(map);
  REQUIRE(relocalizer.ok());
  const Pose queries[] = {PlanarPose(0.0, 0.0, 0.0), PlanarPose(1.0, 0.5, 0.15),
                          PlanarPose(2.0, -0.5, -0.1), PlanarPose(0.5, 1.0, -0.25)};
  double sum_m = 0;
  for (const Pose& X_WB : queries) {
    const std::vector<Detection> detections = DetectThroughLens(map, lens, X_WB);
    REQUIRE(detections.size() >= 4);
    auto result = (*relocalizer)->Relocalize(told, detections);
    const bool found = result.ok() && !result->hypotheses.empty();
    sum_m +=
        found ? (result->hypotheses.front().X_WB.translation() - X_WB.translation()).norm() : 10.0;
  }
  return sum_m / 4;
}

CameraInfo WithLens(DistortionModel model, std::array<double, 8> coefficients) {
  CameraInfo camera = test::RobotCamera();
  camera.intrinsics.distortion_model = model;
  camera.intrinsics.distortion = coefficients;
  return camera;
}

}  // namespace

TEST_CASE("undistorted boxes relocalize as well as a pinhole, and ignoring the lens does not",
          "[objects][distortion]") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo pinhole = test::RobotCamera();
  const double pinhole_error_m = MeanErrorM(map, pinhole, pinhole);
  CHECK(pinhole_error_m < 0.01);
  struct Lens {
    const char* name;
    CameraInfo camera;
  };
  const Lens lenses[] = {
      {"plumb_bob",
       WithLens(DistortionModel::kPlumbBob, {-0.30, 0.09, 0.001, -0.0008, -0.01, 0, 0, 0})},
      {"rational_polynomial", WithLens(DistortionModel::kRationalPolynomial,
                                       {0.6, -0.1, 0.0005, 0.0005, 0.0, 0.95, -0.05, 0.0})},
      {"equidistant",
       WithLens(DistortionModel::kEquidistant, {0.05, -0.02, 0.005, -0.001, 0, 0, 0, 0})},
  };
  for (const Lens& lens : lenses) {
    CameraInfo ignored = lens.camera;
    ignored.intrinsics.distortion_model = DistortionModel::kPlumbBob;
    ignored.intrinsics.distortion.fill(0.0);  // "zero coefficients": taken for a pinhole
    const double right_m = MeanErrorM(map, lens.camera, lens.camera);
    const double ignored_m = MeanErrorM(map, lens.camera, ignored);
    INFO(lens.name << ": pinhole " << pinhole_error_m << " m, right model " << right_m
                   << " m, zero coefficients " << ignored_m << " m");
    CHECK(right_m < pinhole_error_m + 0.01);
    CHECK(ignored_m > 2.0 * right_m + 0.05);
  }
}

TEST_CASE("a box undistorts edge by edge", "[objects][distortion]") {
  CameraInfo camera = WithLens(DistortionModel::kPlumbBob, {-0.3, 0.09, 0, 0, 0, 0, 0, 0});
  const BoxPx centred{300, 220, 340, 260};  // near the centre distortion hardly moves it
  const BoxPx near = internal::UndistortBox(centred, camera.intrinsics);
  CHECK(std::abs(near.x_min_px - centred.x_min_px) < 0.5);
  const BoxPx corner{10, 10, 120, 100};  // barrel distortion pulled it in: it grows outwards
  const BoxPx far = internal::UndistortBox(corner, camera.intrinsics);
  CHECK(far.x_min_px < corner.x_min_px - 5);
  CHECK(far.y_min_px < corner.y_min_px - 5);
  CHECK(internal::UndistortBox(corner, test::RobotCamera().intrinsics).x_min_px == corner.x_min_px);
  CHECK(internal::HasDistortion(WithLens(DistortionModel::kEquidistant, {}).intrinsics));
  CHECK_FALSE(internal::HasDistortion(test::RobotCamera().intrinsics));
}

}  // namespace vireloc
