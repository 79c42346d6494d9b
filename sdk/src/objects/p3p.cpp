#include "objects/p3p.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace vireloc::internal {

std::vector<Pose> SolveP3P(const std::array<Eigen::Vector3d, 3>& points_W,
                           const std::array<Eigen::Vector2d, 3>& pixels,
                           const CameraIntrinsics& k) {
  std::vector<cv::Point3d> object_points(3);
  std::vector<cv::Point2d> image_points(3);
  for (int c = 0; c < 3; ++c) {
    object_points[c] = cv::Point3d(points_W[c].x(), points_W[c].y(), points_W[c].z());
    image_points[c] = cv::Point2d(pixels[c].x(), pixels[c].y());
  }
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<Pose> out;
  int solutions = 0;
  try {
    solutions = cv::solveP3P(object_points, image_points, K, cv::noArray(), rvecs, tvecs,
                             cv::SOLVEPNP_AP3P);
  } catch (const cv::Exception&) {
    return out;  // degenerate input (coincident points): no solution
  }
  for (int s = 0; s < solutions; ++s) {
    // OpenCV returns the world-to-camera transform: X_CW.
    cv::Matx33d R;
    cv::Rodrigues(rvecs[s], R);
    Pose X_CW = Pose::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) X_CW.linear()(r, c) = R(r, c);
      X_CW.translation()(r) = tvecs[s].at<double>(r);
    }
    if (!X_CW.matrix().allFinite()) continue;
    bool in_front = true;
    for (int c = 0; c < 3; ++c) in_front &= (X_CW * points_W[c]).z() > 0.0;
    if (in_front) out.push_back(X_CW.inverse());
  }
  return out;
}

}  // namespace vireloc::internal
