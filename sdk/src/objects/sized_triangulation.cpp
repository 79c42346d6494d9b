// The linear solve, one robust step and the Ceres refinement of (centre, radius).
#include "objects/sized_triangulation.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "objects/conic_projection.hpp"

namespace vireloc::internal {
namespace {

// What one view says, in W: camera centre t, unit box-centre ray b with two unit
// directions e1, e2 across it, and k = 1 / sin(angular radius of the box), 0 for a box
// cut by the image border (its size is not the object's).
struct ViewRay {
  Eigen::Vector3d t, b, e1, e2;
  double k = 0;
};

// Angular radius of the box as seen from the camera: the mean of half the angles
// between its opposite edges, through the box centre.
double BoxAngularRadiusRad(const ObjectObservation& v) {
  const BoxPx& b = v.box;
  const auto angle = [&](double u0, double v0, double u1, double v1) {
    const double c = PixelRayC(v.intrinsics, u0, v0).dot(PixelRayC(v.intrinsics, u1, v1));
    return std::acos(std::clamp(c, -1.0, 1.0));
  };
  return 0.25 * (angle(b.x_min_px, b.center_y_px(), b.x_max_px, b.center_y_px()) +
                 angle(b.center_x_px(), b.y_min_px, b.center_x_px(), b.y_max_px));
}

std::vector<ViewRay> ViewRays(const std::vector<ObjectObservation>& views, double border_margin_px) {
  std::vector<ViewRay> rays;
  rays.reserve(views.size());
  for (const ObjectObservation& v : views) {
    ViewRay r;
    r.t = v.X_WC.translation();
    r.b = v.X_WC.linear() * PixelRayC(v.intrinsics, v.box.center_x_px(), v.box.center_y_px());
    r.e1 = r.b.unitOrthogonal();
    r.e2 = r.b.cross(r.e1);
    const bool whole = UsableEdges(v, border_margin_px).count() == 4;
    if (whole) r.k = 1.0 / std::sin(std::max(BoxAngularRadiusRad(v), 1e-4));
    rays.push_back(r);
  }
  return rays;
}

// Which constraints take part: a view's ray and its size are judged apart, since an
// elongated object's box size changes with the viewing direction while its centre
// ray stays good.
struct Used {
  std::vector<char> ray, size;
};

double DistanceM(const ViewRay& r, const SizedSphere& s) {
  return std::max((s.center_W - r.t).norm(), 0.1);
}

// In standard deviations: the centre's distance across the ray, and the distance
// along it against the one the box size implies.
double AcrossSigmas(const ViewRay& r, const SizedSphere& s, const SizeTriangulationNoise& noise) {
  const Eigen::Vector3d offset = s.center_W - r.t;
  return (offset - r.b * r.b.dot(offset)).norm() / (DistanceM(r, s) * noise.bearing_sigma_rad);
}

double AlongSigmas(const ViewRay& r, const SizedSphere& s, const SizeTriangulationNoise& noise) {
  return std::abs(r.b.dot(s.center_W - r.t) - r.k * s.radius_m) /
         (DistanceM(r, s) * noise.relative_size_sigma);
}

// One robust step: rays and sizes beyond 3 standard deviations (a box of another
// object taken into the track, an occluded one) are dropped while half of each stay.
void DropInconsistent(const std::vector<ViewRay>& rays, const SizedSphere& s,
                      const SizeTriangulationNoise& noise, Used& used) {
  Used keep{std::vector<char>(rays.size(), 0), std::vector<char>(rays.size(), 0)};
  std::size_t rays_kept = 0, sizes_kept = 0, sizes = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    keep.ray[i] = used.ray[i] && AcrossSigmas(rays[i], s, noise) <= 3.0;
    rays_kept += keep.ray[i];
    if (!used.size[i]) continue;
    ++sizes;
    keep.size[i] = AlongSigmas(rays[i], s, noise) <= 3.0;
    sizes_kept += keep.size[i];
  }
  if (2 * rays_kept >= rays.size()) used.ray = std::move(keep.ray);
  if (2 * sizes_kept >= sizes && sizes_kept >= 2) used.size = std::move(keep.size);
}

// The normal equations of the linear rows in (c, r), each row divided by the view's
// distance (from `s`, or in proportion to k when `s` is not known yet: the scale
// cancels, and no guess from coinciding rays can skew the weights).
Eigen::Matrix4d NormalEquations(const std::vector<ViewRay>& rays, const Used& used,
                                const SizedSphere* s, const SizeTriangulationNoise& noise,
                                Eigen::Vector4d* rhs) {
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  rhs->setZero();
  const auto add_row = [&](const Eigen::Vector4d& row, double target, double weight) {
    normal += weight * row * row.transpose();
    *rhs += weight * target * row;
  };
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const ViewRay& r = rays[i];
    const double distance_m = s ? DistanceM(r, *s) : std::max(r.k, 1.0);
    if (used.ray[i]) {
      const double w = 1.0 / std::pow(distance_m * noise.bearing_sigma_rad, 2);
      add_row((Eigen::Vector4d() << r.e1, 0.0).finished(), r.e1.dot(r.t), w);
      add_row((Eigen::Vector4d() << r.e2, 0.0).finished(), r.e2.dot(r.t), w);
    }
    if (used.size[i]) {
      const double w = 1.0 / std::pow(distance_m * noise.relative_size_sigma, 2);
      add_row((Eigen::Vector4d() << r.b, -r.k).finished(), r.b.dot(r.t), w);
    }
  }
  return normal;
}

Status SolveLinear(const std::vector<ViewRay>& rays, const Used& used, bool first,
                   const SizeTriangulationNoise& noise, SizedSphere& s) {
  Eigen::Vector4d rhs;
  const Eigen::Matrix4d normal = NormalEquations(rays, used, first ? nullptr : &s, noise, &rhs);
  const Eigen::LDLT<Eigen::Matrix4d> solver(normal);
  const Eigen::Vector4d x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !(solver.rcond() > 1e-12) || !x.allFinite()) {
    return Status::Error("sphere init: rays and box sizes do not fix the centre");
  }
  s.center_W = x.head<3>();
  s.radius_m = x(3);
  return Status::Ok();
}

// One view's residuals for a sphere (centre, log radius): the angles between its
// box-centre ray and the centre, across the ray in two directions, in bearing sigmas,
// and the log of the distance over the distance its size implies, in size sigmas (0
// without a size). Angles, unlike the linear rows' distances across the ray, do not
// shrink as the centre slides towards the cameras.
struct SphereViewCost {
  ViewRay r;
  bool use_size = false;
  SizeTriangulationNoise noise;
  template <typename T>
  bool operator()(const T* center, const T* log_radius, T* residual) const {
    const Eigen::Matrix<T, 3, 1> offset =
        Eigen::Map<const Eigen::Matrix<T, 3, 1>>(center) - r.t.cast<T>();
    const T along = r.b.cast<T>().dot(offset);
    residual[0] = ceres::atan2(r.e1.cast<T>().dot(offset), along) / T(noise.bearing_sigma_rad);
    residual[1] = ceres::atan2(r.e2.cast<T>().dot(offset), along) / T(noise.bearing_sigma_rad);
    residual[2] = use_size ? (ceres::log(offset.norm()) - log_radius[0] - T(std::log(r.k))) /
                                 T(noise.relative_size_sigma)
                           : T(0);
    return true;
  }
};

// Nonlinear least squares from the linear solution over the constraints still used,
// robust (Cauchy) to what the 3-sigma step left.
void RefineSphere(const std::vector<ViewRay>& rays, const Used& used,
                  const SizeTriangulationNoise& noise, SizedSphere& s) {
  double center[3] = {s.center_W.x(), s.center_W.y(), s.center_W.z()};
  double log_radius = std::log(s.radius_m);
  ceres::Problem problem;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!used.ray[i]) continue;
    auto* cost = new ceres::AutoDiffCostFunction<SphereViewCost, 3, 3, 1>(
        new SphereViewCost{rays[i], used.size[i] != 0, noise});
    problem.AddResidualBlock(cost, new ceres::CauchyLoss(2.0), center, &log_radius);
  }
  ceres::Solver::Options options;
  options.max_num_iterations = 30;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) return;
  s.center_W = Eigen::Vector3d(center[0], center[1], center[2]);
  s.radius_m = std::exp(log_radius);
}

// Largest standard deviation of the centre under the linear model, at `s`. It takes
// the views' errors as independent; errors shared along a track (an occluder, a slow
// drift of the SLAM pose) make it optimistic.
double CenterSigmaM(const std::vector<ViewRay>& rays, const Used& used,
                    const SizeTriangulationNoise& noise, const SizedSphere& s) {
  Eigen::Vector4d rhs;
  const Eigen::Matrix4d normal = NormalEquations(rays, used, &s, noise, &rhs);
  const Eigen::Matrix3d covariance = normal.inverse().topLeftCorner<3, 3>();
  const double largest =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues().maxCoeff();
  return std::isfinite(largest) ? std::sqrt(std::max(0.0, largest))
                                : std::numeric_limits<double>::infinity();
}

}  // namespace

Result<SizedSphere> TriangulateWithSizes(const std::vector<ObjectObservation>& views,
                                         const SizeTriangulationNoise& noise,
                                         double border_margin_px) {
  const std::vector<ViewRay> rays = ViewRays(views, border_margin_px);
  Used used{std::vector<char>(rays.size(), 1), std::vector<char>(rays.size(), 0)};
  int sized = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    used.size[i] = rays[i].k > 0;
    sized += used.size[i];
  }
  if (sized < 2) return Status::Error("sphere init: fewer than 2 whole boxes give a size");
  SizedSphere s;
  // Reweight once with the distances found, judge every constraint, solve again.
  for (int pass = 0; pass < 4; ++pass) {
    if (pass == 2) DropInconsistent(rays, s, noise, used);
    if (Status solved = SolveLinear(rays, used, pass == 0, noise, s); !solved.ok()) return solved;
  }
  if (!(s.radius_m > 0)) return Status::Error("sphere init: box sizes give no positive radius");
  RefineSphere(rays, used, noise, s);
  s.center_sigma_m = CenterSigmaM(rays, used, noise, s);
  return s;
}

}  // namespace vireloc::internal
