// Ceres problem: parameters centre_W (3), angle-axis of R_WO (3), log semi-axes (3).
// Log axes keep the axes positive without bounds constraints. Two silhouette models
// share the parameters: the ellipsoid's own (C* = P Q* P^T) and the cuboid it is
// inscribed in.
#include "objects/ellipsoid_refiner.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>

#include "common/dense_solver_options.hpp"
#include "objects/conic_projection.hpp"

namespace vireloc::internal {
namespace {

// What both silhouette residuals compare with: one view's projection matrix and its
// detection box, less the edges the image border cut.
struct ViewBox {
  ViewBox(const Eigen::Matrix<double, 3, 4>& P, const BoxPx& box, EdgeMask mask) : P(P), mask(mask) {
    target[0] = box.x_min_px;
    target[1] = box.y_min_px;
    target[2] = box.x_max_px;
    target[3] = box.y_max_px;
  }
  template <typename T>
  void EdgeResiduals(const T box[4], T* residuals) const {
    for (int e = 0; e < 4; ++e) residuals[e] = mask.use[e] ? box[e] - T(target[e]) : T(0.0);
  }

  Eigen::Matrix<double, 3, 4> P;
  EdgeMask mask;
  double target[4];
};

struct BoxBoundsResidual : ViewBox {
  using ViewBox::ViewBox;

  template <typename T>
  bool operator()(const T* center, const T* rotation, const T* log_axes, T* residuals) const {
    T R[9];  // column-major
    ceres::AngleAxisToRotationMatrix(rotation, R);
    Eigen::Matrix<T, 3, 4> M;
    const Eigen::Matrix<T, 3, 3> P3 = P.leftCols<3>().cast<T>();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix<T, 3, 1> axis(R[3 * k], R[3 * k + 1], R[3 * k + 2]);
      M.col(k) = P3 * axis;
    }
    const Eigen::Matrix<T, 3, 1> c(center[0], center[1], center[2]);
    M.col(3) = P3 * c + P.col(3).cast<T>();
    using std::exp;
    const Eigen::Matrix<T, 3, 3> C =
        DualConicOf<T>(M, exp(log_axes[0]), exp(log_axes[1]), exp(log_axes[2]));
    T box[4];
    if (!BoxOfDualConic<T>(C, box)) return false;
    EdgeResiduals(box, residuals);
    return true;
  }
};

// The same box-bounds residual for a box-shaped object: the tight image box of the
// cuboid the ellipsoid is inscribed in (half extents = semi-axes, same pose), i.e.
// of its eight projected corners. Furniture is box-shaped: from one side and a
// narrow spread of views, an ellipsoid's silhouette cannot match a desk's boxes
// (its extremes are the desk's near-bottom and far-top corners) and the fit drags
// the centre towards the camera by a fifth of the depth; the cuboid matches them
// exactly. Fails when a corner is behind the camera.
struct CuboidBoxBoundsResidual : ViewBox {
  using ViewBox::ViewBox;

  template <typename T>
  bool operator()(const T* center, const T* rotation, const T* log_axes, T* residuals) const {
    using std::exp;
    Eigen::Matrix<T, 3, 3> R_WO;  // column-major, as ceres writes it
    ceres::AngleAxisToRotationMatrix(rotation, R_WO.data());
    const Eigen::Matrix<T, 3, 1> c(center[0], center[1], center[2]);
    const Eigen::Matrix<T, 3, 1> half(exp(log_axes[0]), exp(log_axes[1]), exp(log_axes[2]));
    T box[4];
    if (!BoxOfCuboid<T>(P, c, R_WO, half, box)) return false;
    EdgeResiduals(box, residuals);
    return true;
  }
};

// Pulls the log semi-axes towards their starting values, weakly: data wins wherever
// the boxes constrain an axis.
struct AxisPriorResidual {
  AxisPriorResidual(const double* start_log_axes, double weight) : weight(weight) {
    for (int k = 0; k < 3; ++k) start[k] = start_log_axes[k];
  }
  template <typename T>
  bool operator()(const T* log_axes, T* residuals) const {
    for (int k = 0; k < 3; ++k) residuals[k] = T(weight) * (log_axes[k] - T(start[k]));
    return true;
  }
  double start[3];
  double weight;
};

// The Manhattan yaw prior (EllipsoidRefineOptions::wall_yaw_rad): zero when the
// object's axes are parallel or at right angles to the walls, which for a box or an
// ellipsoid is the same footprint with its axes swapped.
struct WallAlignmentResidual {
  double wall_yaw_rad;
  double weight_px;
  template <typename T>
  bool operator()(const T* rotation, T* residual) const {
    using std::sin;
    residual[0] = T(weight_px) * sin(T(2.0) * (rotation[2] - T(wall_yaw_rad)));
    return true;
  }
};

// The wall prior's residuals below this many px count fully, far above it about
// logarithmically.
constexpr double kWallAlignmentScalePx = 10.0;

// The gap between the ellipsoid's lowest point and the floor (upright fits: axis 2
// is vertical), in px-equivalents.
struct FloorContactResidual {
  double floor_z_m;
  double weight_px_per_m;
  template <typename T>
  bool operator()(const T* center, const T* log_axes, T* residual) const {
    using std::exp;
    residual[0] = T(weight_px_per_m) * (center[2] - exp(log_axes[2]) - T(floor_z_m));
    return true;
  }
};

// Gaps up to this (in px-equivalents: 20 cm at 100 px/m) count fully, larger ones
// linearly: an estimate a few centimetres off is held firmly, an object that does
// stand higher (a table top is 0.7 m up) is pulled less.
constexpr double kFloorContactHuberPx = 20.0;

// The mean floor height of the views that know it, or NaN.
double MeanFloorZ(const std::vector<ObjectObservation>& views) {
  double sum_m = 0.0;
  int count = 0;
  for (const ObjectObservation& v : views) {
    if (!std::isfinite(v.floor_z_m)) continue;
    sum_m += v.floor_z_m;
    ++count;
  }
  return count > 0 ? sum_m / count : std::numeric_limits<double>::quiet_NaN();
}

Eigen::Matrix<double, 3, 4> ProjectionOf(const ObjectObservation& v) {
  const Pose X_CW = v.X_WC.inverse();
  return ProjectionMatrix(v.intrinsics.fx_px, v.intrinsics.fy_px, v.intrinsics.cx_px,
                          v.intrinsics.cy_px, X_CW.linear(), X_CW.translation());
}

// The robustified cost of `blocks` at the current parameters.
double CostOf(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& blocks) {
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.residual_blocks = blocks;
  double cost = 0.0;
  problem.Evaluate(evaluate, &cost, nullptr, nullptr, nullptr);
  return cost;
}

// One fit with the silhouette model `Residual`, from `initial`; the size prior pulls
// towards `prior_from`'s axes (unless options.prior_radius_m sets it). The summary's
// rms counts the boxes' residuals only, so two models' fits compare on the data.
template <typename Residual>
Result<Ellipsoid> RefineWith(const Ellipsoid& initial, const Ellipsoid& prior_from,
                             const std::vector<ObjectObservation>& views,
                             const EllipsoidRefineOptions& options,
                             EllipsoidRefineSummary* summary) {
  double center[3] = {initial.center_W.x(), initial.center_W.y(), initial.center_W.z()};
  double rotation[3];
  const Eigen::Matrix3d R0 = initial.R_WO;
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R0.data()), rotation);
  if (options.upright) {  // an angle-axis (0, 0, yaw) is a pure yaw; keep x, y at zero
    rotation[2] = std::atan2(R0(1, 0), R0(0, 0));
    rotation[0] = rotation[1] = 0.0;
  }
  double log_axes[3];
  for (int k = 0; k < 3; ++k) log_axes[k] = std::log(initial.semi_axes_m[k]);

  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  int used = 0;
  int edges = 0;
  std::vector<ceres::ResidualBlockId> box_blocks;
  for (const ObjectObservation& v : views) {
    if (!ProjectEllipsoid(initial, v.intrinsics, v.X_WC).ok()) continue;
    const EdgeMask mask = UsableEdges(v, options.border_margin_px);
    if (mask.count() == 0) continue;
    auto residual = std::make_unique<Residual>(ProjectionOf(v), v.box, mask);
    double at_start[4];
    if (!(*residual)(center, rotation, log_axes, at_start)) continue;  // e.g. a corner behind
    auto* cost = new ceres::AutoDiffCostFunction<Residual, 4, 3, 3, 3>(residual.release());
    box_blocks.push_back(problem.AddResidualBlock(cost, new ceres::HuberLoss(options.huber_px),
                                                  center, rotation, log_axes));
    ++used;
    edges += mask.count();
  }
  if (options.upright && problem.HasParameterBlock(rotation)) {
    problem.SetManifold(rotation, new ceres::SubsetManifold(3, {0, 1}));
    if (std::isfinite(options.wall_yaw_rad) && options.wall_alignment_px > 0) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<WallAlignmentResidual, 1, 3>(
              new WallAlignmentResidual{options.wall_yaw_rad, options.wall_alignment_px}),
          new ceres::CauchyLoss(kWallAlignmentScalePx), rotation);
    }
    const double floor_z_m =
        options.on_floor ? MeanFloorZ(views) : std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(floor_z_m) && options.floor_contact_px_per_m > 0) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<FloorContactResidual, 1, 3, 3>(
              new FloorContactResidual{floor_z_m, options.floor_contact_px_per_m}),
          new ceres::HuberLoss(kFloorContactHuberPx), center, log_axes);
    }
  }
  if (options.axis_prior_px > 0) {
    double prior_log_axes[3];
    for (int k = 0; k < 3; ++k) {
      prior_log_axes[k] = options.prior_radius_m > 0 ? std::log(options.prior_radius_m)
                                                     : std::log(prior_from.semi_axes_m[k]);
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AxisPriorResidual, 3, 3>(
                                 new AxisPriorResidual(prior_log_axes, options.axis_prior_px)),
                             nullptr, log_axes);
  }
  if (used < 3) {
    return Status::Error("ellipsoid refine: " + std::to_string(used) +
                         " usable views, need >= 3");
  }
  const ceres::Solver::Options solver_options = DenseSolverOptions(options.max_iterations);
  const double initial_box_cost = CostOf(problem, box_blocks);
  ceres::Solver::Summary solver_summary;
  ceres::Solve(solver_options, &problem, &solver_summary);
  if (!solver_summary.IsSolutionUsable()) {
    return Status::Error("ellipsoid refine: Ceres found no usable solution: " +
                         solver_summary.message);
  }
  Ellipsoid out;
  out.center_W = Eigen::Vector3d(center[0], center[1], center[2]);
  ceres::AngleAxisToRotationMatrix(rotation, ceres::ColumnMajorAdapter3x3(out.R_WO.data()));
  for (int k = 0; k < 3; ++k) out.semi_axes_m[k] = std::exp(log_axes[k]);
  if (!out.semi_axes_m.allFinite() || out.semi_axes_m.maxCoeff() > options.max_axis_m) {
    return Status::Error("ellipsoid refine: semi-axes grew implausibly large");
  }
  for (const ObjectObservation& v : views) {
    if (out.Contains(v.X_WC.translation())) {
      return Status::Error("ellipsoid refine: a camera ended up inside the ellipsoid");
    }
  }
  if (summary != nullptr) {
    summary->views_used = used;
    summary->iterations = static_cast<int>(solver_summary.iterations.size());
    summary->initial_rms_px = std::sqrt(2.0 * initial_box_cost / edges);
    summary->final_rms_px = std::sqrt(2.0 * CostOf(problem, box_blocks) / edges);
    summary->cuboid = std::is_same_v<Residual, CuboidBoxBoundsResidual>;
  }
  return out;
}

}  // namespace

Result<Ellipsoid> RefineEllipsoid(const Ellipsoid& initial,
                                  const std::vector<ObjectObservation>& views,
                                  const EllipsoidRefineOptions& options,
                                  EllipsoidRefineSummary* summary) {
  if (options.silhouette == SilhouetteModel::kEllipsoid) {
    return RefineWith<BoxBoundsResidual>(initial, initial, views, options, summary);
  }
  if (options.silhouette == SilhouetteModel::kCuboid) {
    return RefineWith<CuboidBoxBoundsResidual>(initial, initial, views, options, summary);
  }
  EllipsoidRefineSummary round, boxy;
  // kAuto: the model whose silhouettes explain the boxes better (a round object's
  // boxes fit its ellipsoid, a box-shaped one's its cuboid; both see the same edges).
  auto round_fit = RefineWith<BoxBoundsResidual>(initial, initial, views, options, &round);
  // The cuboid starts where the ellipsoid ended: its corners' min/max make a bumpier
  // cost, and the ellipsoid's fit is already near (same centre and yaw, axes a little
  // larger than the cuboid's half extents).
  auto boxy_fit = RefineWith<CuboidBoxBoundsResidual>(round_fit.ok() ? *round_fit : initial,
                                                      initial, views, options, &boxy);
  const bool take_cuboid =
      boxy_fit.ok() && (!round_fit.ok() || boxy.final_rms_px < round.final_rms_px);
  if (summary != nullptr && (take_cuboid || round_fit.ok())) *summary = take_cuboid ? boxy : round;
  return take_cuboid ? boxy_fit : round_fit;
}

}  // namespace vireloc::internal
