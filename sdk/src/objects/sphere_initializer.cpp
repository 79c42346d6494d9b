// DLT triangulation in normalised image coordinates (better conditioned than pixels);
// with whole boxes, sized_triangulation.hpp adds their sizes.
#include "objects/sphere_initializer.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "objects/conic_projection.hpp"
#include "objects/floor_contact.hpp"
#include "objects/sized_triangulation.hpp"

namespace vireloc::internal {
namespace {

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

double MaxViewSpanRad(const std::vector<ObjectObservation>& views, const Eigen::Vector3d& c_W) {
  double max_rad = 0.0;
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(views.size());
  for (const ObjectObservation& v : views) dirs.push_back((v.X_WC.translation() - c_W).normalized());
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    for (std::size_t j = i + 1; j < dirs.size(); ++j) {
      max_rad = std::max(max_rad, std::acos(std::clamp(dirs[i].dot(dirs[j]), -1.0, 1.0)));
    }
  }
  return max_rad;
}


// Linear DLT over the box-centre rays of `views`; fails for a centre at infinity.
Result<Eigen::Vector3d> TriangulateRays(const std::vector<ObjectObservation>& views) {
  const int n = static_cast<int>(views.size());
  Eigen::MatrixXd A(2 * n, 4);
  for (int i = 0; i < n; ++i) {
    const ObjectObservation& v = views[i];
    const Pose X_CW = v.X_WC.inverse();
    Eigen::Matrix<double, 3, 4> Rt;
    Rt << X_CW.linear(), X_CW.translation();
    const double xn = (v.box.center_x_px() - v.intrinsics.cx_px) / v.intrinsics.fx_px;
    const double yn = (v.box.center_y_px() - v.intrinsics.cy_px) / v.intrinsics.fy_px;
    A.row(2 * i) = xn * Rt.row(2) - Rt.row(0);
    A.row(2 * i + 1) = yn * Rt.row(2) - Rt.row(1);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  if (std::abs(h(3)) < 1e-9 * h.head<3>().norm()) {
    return Status::Error("sphere init: the box-centre rays are parallel (centre at infinity)");
  }
  return Eigen::Vector3d(h.head<3>() / h(3));
}

// Pixel distance between the box centre and the projected point (infinite behind).
double ReprojectionPx(const ObjectObservation& v, const Eigen::Vector3d& c_W, double* depth_m) {
  const Eigen::Vector3d p_C = v.X_WC.inverse() * c_W;
  *depth_m = p_C.z();
  if (p_C.z() <= 0) return std::numeric_limits<double>::infinity();
  return std::hypot(v.intrinsics.fx_px * p_C.x() / p_C.z() + v.intrinsics.cx_px - v.box.center_x_px(),
                    v.intrinsics.fy_px * p_C.y() / p_C.z() + v.intrinsics.cy_px - v.box.center_y_px());
}

// Rays and sizes together when two or more boxes are whole; else the rays alone.
Result<SizedSphere> Triangulate(const std::vector<ObjectObservation>& views,
                                const SphereInitOptions& options) {
  Result<SizedSphere> sized = TriangulateWithSizes(views, options.noise, options.border_margin_px);
  if (sized.ok()) return sized;
  const Result<Eigen::Vector3d> rays_only = TriangulateRays(views);
  if (!rays_only.ok()) return sized;
  // No two whole boxes: the rays alone, radius from the box sizes at that depth.
  SizedSphere sphere;
  sphere.center_W = *rays_only;
  sphere.center_sigma_m = std::numeric_limits<double>::infinity();
  double radius_sum_m = 0;
  for (const ObjectObservation& v : views) {
    const double depth_m = (v.X_WC.inverse() * sphere.center_W).z();
    radius_sum_m +=
        0.5 * depth_m * 0.5 *
        (v.box.width_px() / v.intrinsics.fx_px + v.box.height_px() / v.intrinsics.fy_px);
  }
  sphere.radius_m = radius_sum_m / static_cast<double>(views.size());
  return sphere;
}

// Boxes cut by the image border have their centre off the object's: they are left
// out of the triangulation while enough whole boxes remain.
std::vector<ObjectObservation> WholeBoxViews(const std::vector<ObjectObservation>& all_views,
                                             double border_margin_px) {
  std::vector<ObjectObservation> views;
  for (const ObjectObservation& v : all_views) {
    if (UsableEdges(v, border_margin_px).count() == 4) {
      views.push_back(v);
    }
  }
  const int n_all = static_cast<int>(all_views.size());
  return static_cast<int>(views.size()) < std::max(3, n_all / 3) ? all_views : views;
}

// Triangulates, then once more without the views reprojecting beyond the limit when
// at least two thirds agree. `views` ends as the views used.
Result<SizedSphere> RobustSphere(std::vector<ObjectObservation>& views,
                                 const SphereInitOptions& options) {
  auto sphere = Triangulate(views, options);
  if (!sphere.ok()) return sphere;
  std::vector<ObjectObservation> inliers;
  double depth_m = 0;
  for (const ObjectObservation& v : views) {
    if (ReprojectionPx(v, sphere->center_W, &depth_m) <= options.max_reprojection_px)
      inliers.push_back(v);
  }
  const std::size_t agree = std::max<std::size_t>(3, (2 * views.size() + 2) / 3);
  if (inliers.size() == views.size() || inliers.size() < agree) return sphere;
  views = std::move(inliers);
  return Triangulate(views, options);
}

// The sphere of an object standing on the floor, from each whole box on its own: the
// ray through the lower edge's midpoint meets the floor at the object's near foot;
// the box's width and height at that depth give its size, the centre lies half a
// width behind the foot (along the horizontal ray) and half a height up. The
// per-view centres' spread is taken as the centre's standard deviation as it is, not
// over sqrt(views): their errors share a bias (the unseen depth extent, a leg or an
// occluder lifting the lower edge), which averaging does not shrink.
std::optional<SizedSphere> FloorSphere(const std::vector<ObjectObservation>& views,
                                       double border_margin_px) {
  std::vector<Eigen::Vector3d> centers;
  double radius_sum_m = 0.0;
  for (const ObjectObservation& v : views) {
    const CameraIntrinsics& k = v.intrinsics;
    // A box the border cuts or an occluder clips has not its size.
    if (UsableEdges(v, border_margin_px).count() < 4) continue;
    const std::optional<FloorContact> contact = FloorContactOf(v, border_margin_px, 0.0);
    if (!contact) continue;
    const Eigen::Vector3d& foot_W = contact->foot_W;
    const double depth_m = (v.X_WC.inverse() * foot_W).z();  // the foot's z in C
    const double half_width_m = 0.5 * v.box.width_px() / k.fx_px * depth_m;
    const double half_height_m = 0.5 * v.box.height_px() / k.fy_px * depth_m;
    const Eigen::Vector3d to_foot_W = foot_W - v.X_WC.translation();
    const Eigen::Vector3d horizontal =
        Eigen::Vector3d(to_foot_W.x(), to_foot_W.y(), 0.0).normalized();
    centers.push_back(foot_W + half_width_m * horizontal + Eigen::Vector3d(0, 0, half_height_m));
    radius_sum_m += 0.5 * (half_width_m + half_height_m);
  }
  if (centers.size() < 3) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& c : centers) mean += c / static_cast<double>(centers.size());
  double spread2 = 0.0;
  for (const Eigen::Vector3d& c : centers)
    spread2 += (c - mean).squaredNorm() / static_cast<double>(centers.size());
  SizedSphere sphere;
  sphere.center_W = mean;
  sphere.radius_m = radius_sum_m / static_cast<double>(centers.size());
  sphere.center_sigma_m = std::sqrt(spread2);
  return sphere;
}

// Every rule but the span: in front of every view, reprojecting within the limit,
// no camera inside.
Status CheckSphere(const SizedSphere& sphere, const std::vector<ObjectObservation>& views,
                   const std::vector<ObjectObservation>& all_views,
                   const SphereInitOptions& options) {
  double depth_m = 0;
  for (const ObjectObservation& v : views) {
    const double error_px = ReprojectionPx(v, sphere.center_W, &depth_m);
    if (depth_m < options.min_depth_m) {
      return Status::Error("sphere init: the centre is " + Fmt(depth_m) +
                           " m deep in a view, must be >= " + Fmt(options.min_depth_m));
    }
    if (error_px > options.max_reprojection_px) {
      return Status::Error("sphere init: a box centre reprojects " + Fmt(error_px) +
                           " px off, must be <= " + Fmt(options.max_reprojection_px));
    }
  }
  if (!(sphere.radius_m > 0)) return Status::Error("sphere init: no positive radius");
  for (const ObjectObservation& v : all_views) {
    if ((v.X_WC.translation() - sphere.center_W).norm() <= sphere.radius_m) {
      return Status::Error("sphere init: a camera is inside the sphere of radius " +
                           Fmt(sphere.radius_m) + " m");
    }
  }
  return Status::Ok();
}

// The floor fallback (SphereInitOptions::on_floor) when the rays cannot place the
// object: accepted when the per-view centres agree and pass the sphere checks.
std::optional<Ellipsoid> StandingSphere(const std::vector<ObjectObservation>& views,
                                        const std::vector<ObjectObservation>& all_views,
                                        const SphereInitOptions& options) {
  if (!options.on_floor) return std::nullopt;
  const std::optional<SizedSphere> standing = FloorSphere(views, options.border_margin_px);
  if (!standing || !(standing->center_sigma_m <= options.max_center_sigma_m) ||
      !CheckSphere(*standing, views, all_views, options).ok()) {
    return std::nullopt;
  }
  Ellipsoid result;
  result.center_W = standing->center_W;
  result.semi_axes_m = Eigen::Vector3d::Constant(standing->radius_m);
  return result;
}

}  // namespace

Result<Ellipsoid> InitializeSphere(const std::vector<ObjectObservation>& all_views,
                                   const SphereInitOptions& options,
                                   std::optional<Ellipsoid>* too_narrow) {
  if (too_narrow) too_narrow->reset();
  const int n_all = static_cast<int>(all_views.size());
  if (n_all < 2)
    return Status::Error("sphere init: " + std::to_string(n_all) + " views, need >= 2");
  std::vector<ObjectObservation> views = WholeBoxViews(all_views, options.border_margin_px);
  const std::vector<ObjectObservation> whole_views = views;
  const auto sphere = RobustSphere(views, options);
  if (!sphere.ok()) {
    if (auto standing = StandingSphere(whole_views, all_views, options)) return *standing;
    return sphere.status();
  }
  if (Status s = CheckSphere(*sphere, views, all_views, options); !s.ok()) {
    if (auto standing = StandingSphere(whole_views, all_views, options)) return *standing;
    return s;
  }
  Ellipsoid result;
  result.center_W = sphere->center_W;
  result.semi_axes_m = Eigen::Vector3d::Constant(sphere->radius_m);
  const double span_deg = MaxViewSpanRad(views, sphere->center_W) * 180.0 / M_PI;
  if (span_deg < options.min_view_span_deg &&
      !(sphere->center_sigma_m <= options.max_center_sigma_m)) {
    if (auto standing = StandingSphere(whole_views, all_views, options)) return *standing;
    if (too_narrow) *too_narrow = result;
    return Status::Error("sphere init: views span " + Fmt(span_deg) +
                         " deg, need >= " + Fmt(options.min_view_span_deg) +
                         " (or box sizes fixing the centre to " + Fmt(options.max_center_sigma_m) +
                         " m; they give " + Fmt(sphere->center_sigma_m) + " m)");
  }
  return result;
}

}  // namespace vireloc::internal
