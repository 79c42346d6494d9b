#include "points/metric_point_pose.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <random>

#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The whitened residuals of every correspondence for a camera X_WC. A map point's
// uncertainty lies along the ray it was triangulated from (u, sigma_m); projected into
// this camera it blurs the image along one direction v = d(pixel)/d(p) u only, so the
// residual is split along v (noise: pixel and sigma_m |v|) and across it (pixel noise
// alone): across, every point is as sharp as its pixel, whichever way the camera sees it.
// A point behind the camera gets a huge residual.
class Whitener {
 public:
  Whitener(const std::vector<PointCorrespondence>& c, double focal_px, double pixel_sigma_px)
      : c_(c), focal_px_(focal_px), pixel_sigma_px_(pixel_sigma_px) {}

  double Residual(std::size_t i, const Pose& X_CW, Eigen::Vector2d* whitened) const {
    const PointCorrespondence& c = c_[i];
    const Eigen::Vector3d p_C = X_CW * c.p_W;
    if (!(p_C.z() > 0)) {
      *whitened = Eigen::Vector2d::Constant(1e9);
      return 1e9;
    }
    const Eigen::Vector2d r = (p_C.hnormalized() - c.normalized) * focal_px_;
    Eigen::Matrix<double, 2, 3> d_projection;
    d_projection << 1, 0, -p_C.x() / p_C.z(), 0, 1, -p_C.y() / p_C.z();
    const Eigen::Vector3d u = (c.p_W - c.seen_from_W).normalized();
    const Eigen::Vector2d v = focal_px_ / p_C.z() * d_projection * (X_CW.linear() * u);
    const double blur_px = c.sigma_m * v.norm();
    if (!(blur_px > 1e-9 * pixel_sigma_px_) || !u.allFinite()) {
      *whitened = r / pixel_sigma_px_;
    } else {
      const Eigen::Vector2d along = v.normalized();
      const Eigen::Vector2d across(-along.y(), along.x());
      *whitened = Eigen::Vector2d(along.dot(r) / std::hypot(pixel_sigma_px_, blur_px),
                                  across.dot(r) / pixel_sigma_px_);
    }
    return whitened->norm();
  }

  std::size_t size() const { return c_.size(); }

 private:
  const std::vector<PointCorrespondence>& c_;
  double focal_px_, pixel_sigma_px_;
};

Pose FromRodrigues(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = R.at<double>(r, c);
    X.translation()(r) = tvec.at<double>(r);
  }
  return X;
}

// X_WB moved by d = (x, y, z, roll, pitch, yaw) about W's axes at the base origin.
Pose Perturbed(const Pose& X_WB, const Vector6d& d) {
  Pose out = X_WB;
  out.translation() += d.head<3>();
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(d(5), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(d(4), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(d(3), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  out.linear() = R * X_WB.linear();
  return out;
}

std::vector<std::size_t> Inliers(const Whitener& w, const Pose& X_WC, double max_whitened) {
  const Pose X_CW = X_WC.inverse();
  std::vector<std::size_t> inliers;
  Eigen::Vector2d e;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w.Residual(i, X_CW, &e) <= max_whitened) inliers.push_back(i);
  }
  return inliers;
}

Eigen::VectorXd Stacked(const Whitener& w, const std::vector<std::size_t>& inliers,
                        const Pose& X_WB, const Pose& X_BC) {
  const Pose X_WC = X_WB * X_BC;
  const Pose X_CW = X_WC.inverse();
  Eigen::VectorXd r(2 * inliers.size());
  Eigen::Vector2d e;
  for (std::size_t k = 0; k < inliers.size(); ++k) {
    w.Residual(inliers[k], X_CW, &e);
    r.segment<2>(2 * k) = e;
  }
  return r;
}

Eigen::MatrixXd Jacobian(const Whitener& w, const std::vector<std::size_t>& inliers,
                         const Pose& X_WB, const Pose& X_BC) {
  constexpr double kStep = 1e-6;
  Eigen::MatrixXd J(2 * inliers.size(), 6);
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d(k) = kStep;
    J.col(k) = (Stacked(w, inliers, Perturbed(X_WB, d), X_BC) -
                Stacked(w, inliers, Perturbed(X_WB, -d), X_BC)) /
               (2 * kStep);
  }
  return J;
}

// Gauss-Newton on the whitened residuals of the inliers, a few damped steps.
Pose Refine(const Whitener& w, const std::vector<std::size_t>& inliers, Pose X_WB,
            const Pose& X_BC) {
  double cost = Stacked(w, inliers, X_WB, X_BC).squaredNorm();
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Eigen::VectorXd r = Stacked(w, inliers, X_WB, X_BC);
    const Eigen::MatrixXd J = Jacobian(w, inliers, X_WB, X_BC);
    const Matrix6d H = J.transpose() * J + 1e-9 * Matrix6d::Identity();
    const Vector6d step = -H.ldlt().solve(J.transpose() * r);
    const Pose next = Perturbed(X_WB, step);
    const double next_cost = Stacked(w, inliers, next, X_BC).squaredNorm();
    if (!(next_cost < cost)) break;
    X_WB = next;
    const bool converged = cost - next_cost < 1e-6 * cost;
    cost = next_cost;
    if (converged) break;
  }
  return X_WB;
}

// The best camera pose of the RANSAC over AP3P samples of four, by whitened inliers.
std::optional<Pose> Ransac(const std::vector<PointCorrespondence>& c, const Whitener& w,
                           const MetricPoseOptions& options, std::vector<std::size_t>* best) {
  std::mt19937 rng(20261225);  // fixed: the same query gives the same answer
  std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
  const double max_whitened = options.max_reprojection_px / options.pixel_sigma_px;
  const cv::Matx33d K = cv::Matx33d::eye();
  std::optional<Pose> best_X_WC;
  int iterations = options.ransac_iterations;
  for (int it = 0; it < iterations; ++it) {
    std::size_t s[4];
    for (int k = 0; k < 4; ++k) {
      do s[k] = pick(rng);
      while (std::find(s, s + k, s[k]) != s + k);
    }
    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> image;
    for (std::size_t k : s) {
      object.emplace_back(c[k].p_W.x(), c[k].p_W.y(), c[k].p_W.z());
      image.emplace_back(c[k].normalized.x(), c[k].normalized.y());
    }
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_AP3P))
      continue;
    const Pose X_WC = FromRodrigues(rvec, tvec).inverse();
    if (!X_WC.matrix().allFinite()) continue;
    std::vector<std::size_t> inliers = Inliers(w, X_WC, max_whitened);
    if (inliers.size() <= best->size()) continue;
    *best = std::move(inliers);
    best_X_WC = X_WC;
    // Enough samples for 99 % confidence of one all-inlier sample at this inlier ratio.
    const double ratio = static_cast<double>(best->size()) / static_cast<double>(c.size());
    const double all_inlier = std::pow(ratio, 4);
    if (all_inlier >= 1.0) break;
    const double needed = std::log(0.01) / std::log(1.0 - all_inlier);
    iterations = std::min(iterations, static_cast<int>(std::ceil(needed)) + it + 1);
  }
  return best_X_WC;
}

void ApplyFloors(const MetricPoseOptions& options, Matrix6d* covariance) {
  const double position2 = options.min_position_sigma_m * options.min_position_sigma_m;
  const double angle2 = std::pow(DegToRad(options.min_angle_sigma_deg), 2);
  for (int k = 0; k < 6; ++k)
    (*covariance)(k, k) = std::max((*covariance)(k, k), k < 3 ? position2 : angle2);
}

}  // namespace

std::string NotAGroundRobotPose(const Pose& X_WB, const Pose& reference_X_WB, double max_tilt_deg,
                                double max_height_offset_m) {
  if (!X_WB.matrix().allFinite()) return "not finite";
  const double tilt_deg = RadToDeg(std::acos(std::clamp(X_WB.linear()(2, 2), -1.0, 1.0)));
  const double height_offset_m =
      std::abs(X_WB.translation().z() - reference_X_WB.translation().z());
  if (tilt_deg <= max_tilt_deg && height_offset_m <= max_height_offset_m) return "";
  char text[160];
  std::snprintf(text, sizeof(text),
                "not a ground robot's: tilted %.1f deg (max %.1f), %.2f m off the keyframe's "
                "height (max %.2f)",
                tilt_deg, max_tilt_deg, height_offset_m, max_height_offset_m);
  return text;
}

std::optional<MetricPose> SolveMetricPose(const std::vector<PointCorrespondence>& correspondences,
                                          const Pose& X_BC, double focal_px,
                                          const Pose& reference_X_WB,
                                          const MetricPoseOptions& options, std::string* why) {
  const int n = static_cast<int>(correspondences.size());
  if (n < options.min_inliers || n < 4) {
    *why = std::to_string(n) + " matches with map points < " + std::to_string(options.min_inliers);
    return std::nullopt;
  }
  const Whitener whitener(correspondences, focal_px, options.pixel_sigma_px);
  std::vector<std::size_t> inliers;
  const std::optional<Pose> sampled = Ransac(correspondences, whitener, options, &inliers);
  if (!sampled || static_cast<int>(inliers.size()) < options.min_inliers) {
    *why = "PnP: " + std::to_string(inliers.size()) + " inliers of " + std::to_string(n) + " < " +
           std::to_string(options.min_inliers);
    return std::nullopt;
  }
  const double max_whitened = options.max_reprojection_px / options.pixel_sigma_px;
  Pose X_WB = Refine(whitener, inliers, *sampled * X_BC.inverse(), X_BC);
  // The refined pose may gain or lose inliers: refine once more on its own set.
  inliers = Inliers(whitener, X_WB * X_BC, max_whitened);
  if (static_cast<int>(inliers.size()) < options.min_inliers) {
    *why = "PnP: " + std::to_string(inliers.size()) + " inliers after refinement";
    return std::nullopt;
  }
  X_WB = Refine(whitener, inliers, X_WB, X_BC);
  if (const std::string bad = NotAGroundRobotPose(X_WB, reference_X_WB, options.max_tilt_deg,
                                                  options.max_height_offset_m);
      !bad.empty()) {
    *why = "PnP pose is " + bad;
    return std::nullopt;
  }
  MetricPose pose;
  pose.X_WB = X_WB;
  pose.inliers = static_cast<int>(inliers.size());
  pose.correspondences = n;
  const Eigen::VectorXd r = Stacked(whitener, inliers, X_WB, X_BC);
  pose.rms_px = std::sqrt(r.squaredNorm() / static_cast<double>(inliers.size()));
  const Eigen::MatrixXd J = Jacobian(whitener, inliers, X_WB, X_BC);
  pose.covariance = (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse();
  ApplyFloors(options, &pose.covariance);
  return pose;
}

}  // namespace vireloc::internal
