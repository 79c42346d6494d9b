// The linear solve, one robust step and the Ceres refinement of (centre, radius).
#include "objects/sized_triangulation.hpp"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "objects/conic_projection.hpp"

namespace vireloc::internal {
namespace {

// Unit ray through pixel (u, v) of `v`'s camera, in W.
Eigen::Vector3d RayW(const ObjectObservation& v, double u_px, double v_px) {
  const Eigen::Vector3d ray_C((u_px - v.intrinsics.cx_px) / v.intrinsics.fx_px,
                              (v_px - v.intrinsics.cy_px) / v.intrinsics.fy_px, 1.0);
  return v.X_WC.linear() * ray_C.normalized();
}

// Angular radius of the box as seen from the camera: the mean of half the angles
// between its opposite edges, through the box centre.
double BoxAngularRadiusRad(const ObjectObservation& v) {
  const BoxPx& b = v.box;
  const double across = std::acos(std::clamp(
      RayW(v, b.x_min_px, b.center_y_px()).dot(RayW(v, b.x_max_px, b.center_y_px())), -1.0, 1.0));
  const double down = std::acos(std::clamp(
      RayW(v, b.center_x_px(), b.y_min_px).dot(RayW(v, b.center_x_px(), b.y_max_px)), -1.0, 1.0));
  return 0.25 * (across + down);
}

// How far view v is from `sphere`, in standard deviations of the worse of its two
// constraints (direction; distance through size when `sized`).
double NormalizedResidual(const ObjectObservation& v, bool sized, const SizedSphere& sphere,
                          const SizeTriangulationNoise& noise) {
  const Eigen::Vector3d t = v.X_WC.translation();
  const Eigen::Vector3d b = RayW(v, v.box.center_x_px(), v.box.center_y_px());
  const Eigen::Vector3d offset = sphere.center_W - t;
  const double distance_m = std::max(offset.norm(), 0.1);
  const double across = (offset - b * b.dot(offset)).norm() / (distance_m * noise.bearing_sigma_rad);
  if (!sized) return across;
  const double k = 1.0 / std::sin(std::max(BoxAngularRadiusRad(v), 1e-4));
  const double along = std::abs(b.dot(offset) - k * sphere.radius_m) / (distance_m * noise.relative_size_sigma);
  return std::max(across, along);
}

// One robust step: views beyond 3 standard deviations (a box of another object
// taken into the track, an occluded one) are dropped while half the views stay.
void DropInconsistentViews(const std::vector<ObjectObservation>& views, const std::vector<char>& sized,
                           const SizedSphere& sphere, const SizeTriangulationNoise& noise,
                           std::vector<char>& used) {
  std::vector<char> keep(views.size(), 0);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    keep[i] = NormalizedResidual(views[i], sized[i] != 0, sphere, noise) <= 3.0;
    kept += keep[i];
  }
  if (2 * kept >= views.size()) used = std::move(keep);
}

// One view's residuals for a sphere (centre, log radius): the angle between its
// box-centre ray and the centre, in bearing sigmas, and (for a whole box) the log of
// the distance over the distance its size implies, in size sigmas. Angles, unlike
// the linear rows' distances across the ray, do not shrink as the centre slides
// towards the cameras.
struct SphereViewCost {
  Eigen::Vector3d t, b;
  double k;  // 1 / sin(angular radius); 0 = no size
  SizeTriangulationNoise noise;
  template <typename T>
  bool operator()(const T* center, const T* log_radius, T* residual) const {
    const Eigen::Matrix<T, 3, 1> offset(center[0] - T(t.x()), center[1] - T(t.y()), center[2] - T(t.z()));
    const T distance = offset.norm();
    const Eigen::Matrix<T, 3, 1> bT = b.cast<T>();
    const T along = bT.dot(offset);
    const T across = bT.cross(offset).norm();
    residual[0] = ceres::atan2(across, along) / T(noise.bearing_sigma_rad);
    residual[1] = k > 0 ? (ceres::log(distance) - log_radius[0] - T(std::log(k))) / T(noise.relative_size_sigma)
                        : T(0);
    return true;
  }
};

// Nonlinear least squares from the linear solution, robust (Cauchy) to a stray box.
void RefineSphere(const std::vector<ObjectObservation>& views, const std::vector<char>& sized,
                  const SizeTriangulationNoise& noise, SizedSphere& sphere) {
  double center[3] = {sphere.center_W.x(), sphere.center_W.y(), sphere.center_W.z()};
  double log_radius = std::log(sphere.radius_m);
  ceres::Problem problem;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const ObjectObservation& v = views[i];
    const double k = sized[i] ? 1.0 / std::sin(std::max(BoxAngularRadiusRad(v), 1e-4)) : 0.0;
    auto* cost = new ceres::AutoDiffCostFunction<SphereViewCost, 2, 3, 1>(
        new SphereViewCost{v.X_WC.translation(), RayW(v, v.box.center_x_px(), v.box.center_y_px()), k, noise});
    problem.AddResidualBlock(cost, new ceres::CauchyLoss(2.0), center, &log_radius);
  }
  ceres::Solver::Options options;
  options.max_num_iterations = 30;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) return;
  sphere.center_W = Eigen::Vector3d(center[0], center[1], center[2]);
  sphere.radius_m = std::exp(log_radius);
}

}  // namespace

Result<SizedSphere> TriangulateWithSizes(const std::vector<ObjectObservation>& views,
                                         const SizeTriangulationNoise& noise) {
  std::vector<char> sized(views.size(), 0);
  int sized_count = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const ObjectObservation& v = views[i];
    sized[i] = UncutEdges(v.box, v.intrinsics.width_px, v.intrinsics.height_px, 2.0).count() == 4;
    sized_count += sized[i];
  }
  if (sized_count < 2) return Status::Error("sphere init: fewer than 2 whole boxes give a size");
  SizedSphere sphere;
  Eigen::Matrix4d normal;
  std::vector<char> used(views.size(), 1);
  for (int iteration = 0; iteration < 4; ++iteration) {
    if (iteration == 2) DropInconsistentViews(views, sized, sphere, noise, used);
    normal.setZero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    const auto add_row = [&](const Eigen::Vector4d& row, double target, double weight) {
      normal += weight * row * row.transpose();
      rhs += weight * target * row;
    };
    for (std::size_t i = 0; i < views.size(); ++i) {
      if (!used[i]) continue;
      const ObjectObservation& v = views[i];
      const Eigen::Vector3d t = v.X_WC.translation();
      const Eigen::Vector3d b = RayW(v, v.box.center_x_px(), v.box.center_y_px());
      // First pass: distances in proportion to 1 / sin(a_i) (the scale cancels), so
      // no guess from coinciding rays can skew the weights.
      const double k = 1.0 / std::sin(std::max(BoxAngularRadiusRad(v), 1e-4));
      const double distance_m = iteration == 0 ? k : std::max((sphere.center_W - t).norm(), 0.1);
      // Two directions across the ray: a basis of (I - b b^T).
      const Eigen::Vector3d e1 = b.unitOrthogonal(), e2 = b.cross(e1);
      const double across_weight = 1.0 / std::pow(distance_m * noise.bearing_sigma_rad, 2);
      for (const Eigen::Vector3d& e : {e1, e2}) {
        add_row((Eigen::Vector4d() << e, 0.0).finished(), e.dot(t), across_weight);
      }
      if (!sized[i]) continue;
      const double range_weight = 1.0 / std::pow(distance_m * noise.relative_size_sigma, 2);
      add_row((Eigen::Vector4d() << b, -k).finished(), b.dot(t), range_weight);
    }
    const Eigen::LDLT<Eigen::Matrix4d> solver(normal);
    if (solver.info() != Eigen::Success || !(solver.rcond() > 1e-12)) {
      return Status::Error("sphere init: rays and box sizes do not fix the centre");
    }
    const Eigen::Vector4d x = solver.solve(rhs);
    if (!x.allFinite()) return Status::Error("sphere init: rays and box sizes do not fix the centre");
    sphere.center_W = x.head<3>();
    sphere.radius_m = x(3);
  }
  if (!(sphere.radius_m > 0)) return Status::Error("sphere init: box sizes give no positive radius");
  RefineSphere(views, sized, noise, sphere);
  const Eigen::Matrix3d covariance = normal.inverse().topLeftCorner<3, 3>();
  sphere.center_sigma_m =
      std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues().maxCoeff()));
  return sphere;
}

}  // namespace vireloc::internal
