// Ceres problems over the camera pose, the ellipsoids constant: either all six degrees
// of freedom (R_CW as angle-axis, t_CW) or, for a ground robot, the base's planar pose
// (x, y, yaw of X_WB) with the camera at its fixed X_BC.
#include "objects/camera_pose_refiner.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "common/dense_solver_options.hpp"
#include "objects/conic_projection.hpp"

namespace vireloc::internal {
namespace {

// The box-bounds residual of one ellipsoid for a world-to-camera transform [R_CW | t_CW].
struct BoxResidual {
  BoxResidual(const Eigen::Matrix3d& K, const Eigen::Matrix4d& X_WO, const BoxPx& box,
              EdgeMask mask, const Eigen::Vector3d& axes)
      : K(K), X_WO(X_WO), mask(mask), axes(axes) {
    target[0] = box.x_min_px;
    target[1] = box.y_min_px;
    target[2] = box.x_max_px;
    target[3] = box.y_max_px;
  }

  template <typename T>
  bool Evaluate(const Eigen::Matrix<T, 3, 4>& Rt_CW, T* residuals) const {
    const Eigen::Matrix<T, 3, 4> M = K.cast<T>() * Rt_CW * X_WO.cast<T>();
    const Eigen::Matrix<T, 3, 3> C = DualConicOf<T>(M, T(axes.x()), T(axes.y()), T(axes.z()));
    T box[4];
    if (!BoxOfDualConic<T>(C, box)) return false;
    for (int e = 0; e < 4; ++e) residuals[e] = mask.use[e] ? box[e] - T(target[e]) : T(0.0);
    return true;
  }

  Eigen::Matrix3d K;
  Eigen::Matrix4d X_WO;
  EdgeMask mask;
  Eigen::Vector3d axes;
  double target[4];
};

struct SixDofResidual {
  template <typename T>
  bool operator()(const T* rotation_CW, const T* t_CW, T* residuals) const {
    T R[9];  // column-major
    ceres::AngleAxisToRotationMatrix(rotation_CW, R);
    Eigen::Matrix<T, 3, 4> Rt;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) Rt(r, c) = R[3 * c + r];
      Rt(c, 3) = t_CW[c];
    }
    return box.Evaluate(Rt, residuals);
  }
  BoxResidual box;
};

// X_CW = X_CB * X_BW(x, y, yaw): the base on the floor, upright.
struct PlanarResidual {
  template <typename T>
  bool operator()(const T* x_y_yaw, T* residuals) const {
    const T c = cos(x_y_yaw[2]), s = sin(x_y_yaw[2]);
    Eigen::Matrix<T, 3, 3> R_BW;
    R_BW << c, s, T(0), -s, c, T(0), T(0), T(0), T(1);
    const Eigen::Matrix<T, 3, 1> t_WB(x_y_yaw[0], x_y_yaw[1], T(0));
    const Eigen::Matrix<T, 3, 3> R_CB = X_CB.linear().cast<T>();
    Eigen::Matrix<T, 3, 4> Rt;
    Rt.template leftCols<3>() = R_CB * R_BW;
    Rt.col(3) = R_CB * (-(R_BW * t_WB)) + X_CB.translation().cast<T>();
    return box.Evaluate(Rt, residuals);
  }
  BoxResidual box;
  Pose X_CB;
};

// The residual blocks of the usable matches (projectable, with an uncut edge).
template <typename MakeCost>
int AddMatches(const Pose& X_WC, const CameraIntrinsics& k,
               const std::vector<PoseRefineMatch>& matches, const PoseRefineOptions& options,
               ceres::Problem* problem, MakeCost make_cost) {
  Eigen::Matrix3d K;
  K << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1;
  int used = 0;
  for (const PoseRefineMatch& m : matches) {
    if (m.ellipsoid == nullptr || !ProjectEllipsoid(*m.ellipsoid, k, X_WC).ok()) continue;
    const EdgeMask mask =
        Both(UncutEdges(m.box, k.width_px, k.height_px, options.border_margin_px), m.unoccluded);
    if (mask.count() == 0) continue;
    make_cost(BoxResidual(K, m.ellipsoid->X_WO().matrix(), m.box, mask, m.ellipsoid->semi_axes_m),
              problem, new ceres::HuberLoss(options.huber_px));
    ++used;
  }
  return used;
}

Status Solve(const PoseRefineOptions& options, ceres::Problem* problem) {
  const ceres::Solver::Options solver_options = DenseSolverOptions(options.max_iterations);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, problem, &summary);
  if (!summary.IsSolutionUsable()) {
    return Status::Error("camera pose refine: Ceres found no usable solution: " + summary.message);
  }
  return Status::Ok();
}

}  // namespace

Result<Pose> RefineCameraPose(const Pose& X_WC, const CameraIntrinsics& k,
                              const std::vector<PoseRefineMatch>& matches,
                              const PoseRefineOptions& options) {
  const Pose X_CW = X_WC.inverse();
  double rotation[3];
  const Eigen::Matrix3d R0 = X_CW.linear();
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R0.data()), rotation);
  double t[3] = {X_CW.translation().x(), X_CW.translation().y(), X_CW.translation().z()};
  ceres::Problem problem;
  const int used =
      AddMatches(X_WC, k, matches, options, &problem,
                 [&](BoxResidual box, ceres::Problem* p, ceres::LossFunction* loss) {
                   p->AddResidualBlock(new ceres::AutoDiffCostFunction<SixDofResidual, 4, 3, 3>(
                                           new SixDofResidual{std::move(box)}),
                                       loss, rotation, t);
                 });
  if (used < 3) {
    return Status::Error("camera pose refine: " + std::to_string(used) +
                         " usable matches, need >= 3");
  }
  if (Status s = Solve(options, &problem); !s) return s;
  Pose X_CW_refined = Pose::Identity();
  Eigen::Matrix3d R;
  ceres::AngleAxisToRotationMatrix(rotation, ceres::ColumnMajorAdapter3x3(R.data()));
  X_CW_refined.linear() = R;
  X_CW_refined.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return Pose(X_CW_refined.inverse());
}

Result<Pose> RefinePlanarBasePose(const Pose& X_WB, const Pose& X_BC, const CameraIntrinsics& k,
                                  const std::vector<PoseRefineMatch>& matches,
                                  const PoseRefineOptions& options) {
  double x_y_yaw[3] = {X_WB.translation().x(), X_WB.translation().y(), YawOf(X_WB)};
  const Pose X_CB = X_BC.inverse();
  ceres::Problem problem;
  const int used =
      AddMatches(PlanarPose(x_y_yaw[0], x_y_yaw[1], x_y_yaw[2]) * X_BC, k, matches, options,
                 &problem, [&](BoxResidual box, ceres::Problem* p, ceres::LossFunction* loss) {
                   p->AddResidualBlock(new ceres::AutoDiffCostFunction<PlanarResidual, 4, 3>(
                                           new PlanarResidual{std::move(box), X_CB}),
                                       loss, x_y_yaw);
                 });
  if (used < 2) {
    return Status::Error("planar pose refine: " + std::to_string(used) +
                         " usable matches, need >= 2");
  }
  if (Status s = Solve(options, &problem); !s) return s;
  return PlanarPose(x_y_yaw[0], x_y_yaw[1], x_y_yaw[2]);
}

}  // namespace vireloc::internal
