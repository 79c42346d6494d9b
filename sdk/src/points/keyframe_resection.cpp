#include "points/keyframe_resection.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

double MedianParallaxDeg(const std::vector<Eigen::Vector2d>& keyframe_rays,
                         const std::vector<Eigen::Vector2d>& query_rays,
                         const Eigen::Matrix3d& R_QK, const cv::Mat& mask) {
  std::vector<double> angles;
  for (std::size_t i = 0; i < keyframe_rays.size(); ++i) {
    if (!mask.at<unsigned char>(static_cast<int>(i))) continue;
    const Eigen::Vector3d a = (R_QK * keyframe_rays[i].homogeneous()).normalized();
    const Eigen::Vector3d b = query_rays[i].homogeneous().normalized();
    angles.push_back(std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
  }
  if (angles.empty()) return 0;
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  return RadToDeg(angles[angles.size() / 2]);
}

// The point nearest (least squares) to the rays c_k + s d_k.
Eigen::Vector3d NearestPoint(const std::vector<const KeyframeBearing*>& rays,
                             double* weakest_eigenvalue) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const KeyframeBearing* ray : rays) {
    const Eigen::Matrix3d P =
        Eigen::Matrix3d::Identity() - ray->direction_W * ray->direction_W.transpose();
    A += P;
    b += P * ray->X_WK.translation();
  }
  *weakest_eigenvalue = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A).eigenvalues().minCoeff();
  return A.ldlt().solve(b);
}

double DistanceToRay(const Eigen::Vector3d& p, const KeyframeBearing& ray, double* along) {
  const Eigen::Vector3d v = p - ray.X_WK.translation();
  *along = v.dot(ray.direction_W);
  return (v - *along * ray.direction_W).norm();
}

}  // namespace

std::optional<KeyframeBearing> EstimateBearing(const std::vector<Eigen::Vector2d>& keyframe_rays,
                                               const std::vector<Eigen::Vector2d>& query_rays,
                                               const Pose& X_WK, double focal_px,
                                               const ResectionOptions& options, std::string* why) {
  const int n = static_cast<int>(keyframe_rays.size());
  if (n < std::max(options.min_inliers, 5)) {
    *why = std::to_string(n) + " matches < " + std::to_string(options.min_inliers);
    return std::nullopt;
  }
  std::vector<cv::Point2d> key, query;
  for (int i = 0; i < n; ++i) {
    key.emplace_back(keyframe_rays[i].x(), keyframe_rays[i].y());
    query.emplace_back(query_rays[i].x(), query_rays[i].y());
  }
  cv::Mat mask;
  const cv::Mat E =
      cv::findEssentialMat(key, query, cv::Mat::eye(3, 3, CV_64F), cv::RANSAC, 0.999,
                           options.max_epipolar_px / focal_px, options.ransac_iterations, mask);
  if (E.rows != 3 || E.cols != 3) {  // several solutions stacked, or none: ambiguous
    *why = "essential matrix: no unique solution";
    return std::nullopt;
  }
  cv::Mat R, t;
  const int inliers = cv::recoverPose(E, key, query, cv::Mat::eye(3, 3, CV_64F), R, t, mask);
  if (inliers < options.min_inliers) {
    *why = "essential matrix: " + std::to_string(inliers) + " inliers < " +
           std::to_string(options.min_inliers);
    return std::nullopt;
  }
  Eigen::Matrix3d R_QK;
  Eigen::Vector3d t_QK;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_QK(r, c) = R.at<double>(r, c);
    t_QK(r) = t.at<double>(r);
  }
  KeyframeBearing bearing;
  bearing.X_WK = X_WK;
  bearing.R_WQ = X_WK.linear() * R_QK.transpose();
  bearing.inliers = inliers;
  bearing.parallax_deg = MedianParallaxDeg(keyframe_rays, query_rays, R_QK, mask);
  // p_Q = R_QK p_K + t_QK: the query's centre in K is -R_QK^T t_QK (unit length).
  if (bearing.parallax_deg >= options.min_parallax_deg)
    bearing.direction_W = (X_WK.linear() * (-R_QK.transpose() * t_QK)).normalized();
  return bearing;
}

std::optional<Resection> Resect(const std::vector<KeyframeBearing>& bearings, std::size_t anchor,
                                const ResectionOptions& options, std::string* why) {
  const KeyframeBearing& a = bearings[anchor];
  Resection out;
  out.inliers = a.inliers;
  if (!a.has_direction()) {
    // At the keyframe: its centre, the orientation the images agree on.
    out.X_WQ.linear() = a.R_WQ;
    out.X_WQ.translation() = a.X_WK.translation();
    return out;
  }
  const double max_rotation_rad = DegToRad(options.max_rotation_disagreement_deg);
  const double min_cos = std::cos(DegToRad(options.min_ray_angle_deg));
  std::vector<const KeyframeBearing*> rays{&a};
  bool crossed = false;
  for (std::size_t j = 0; j < bearings.size(); ++j) {
    const KeyframeBearing& b = bearings[j];
    if (j == anchor || !b.has_direction()) continue;
    if (Eigen::AngleAxisd(a.R_WQ.transpose() * b.R_WQ).angle() > max_rotation_rad) continue;
    rays.push_back(&b);
    crossed |= std::abs(a.direction_W.dot(b.direction_W)) < min_cos;
  }
  if (!crossed) {
    *why = "no agreeing keyframe ray crosses the anchor's";
    return std::nullopt;
  }
  // Drop the ray farthest from the intersection until all pass (the anchor stays).
  while (true) {
    double weakest = 0;
    const Eigen::Vector3d c = NearestPoint(rays, &weakest);
    std::size_t worst = 0;
    double worst_distance = -1;
    bool behind = false;
    for (std::size_t k = 0; k < rays.size(); ++k) {
      double along = 0;
      const double d = DistanceToRay(c, *rays[k], &along);
      behind |= along <= 0;
      if (k > 0 && (d > worst_distance || along <= 0)) {
        worst_distance = along <= 0 ? 1e9 : d;
        worst = k;
      }
    }
    const bool anchor_ok = [&] {
      double along = 0;
      return DistanceToRay(c, a, &along) <= options.max_ray_distance_m && along > 0;
    }();
    if (!behind && worst_distance <= options.max_ray_distance_m && anchor_ok && weakest > 1e-3) {
      out.X_WQ.linear() = a.R_WQ;
      out.X_WQ.translation() = c;
      out.rays = static_cast<int>(rays.size());
      return out;
    }
    if (rays.size() <= 2 || worst == 0) {
      *why = "the keyframe rays do not meet";
      return std::nullopt;
    }
    rays.erase(rays.begin() + static_cast<std::ptrdiff_t>(worst));
    crossed = false;
    for (std::size_t k = 1; k < rays.size(); ++k)
      crossed |= std::abs(a.direction_W.dot(rays[k]->direction_W)) < min_cos;
    if (!crossed) {
      *why = "the keyframe rays that meet are parallel";
      return std::nullopt;
    }
  }
}

}  // namespace vireloc::internal
