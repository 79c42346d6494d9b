// Ceres problem over R_CW (angle-axis) and t_CW; the ellipsoids are constants.
#include "objects/camera_pose_refiner.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "objects/conic_projection.hpp"

namespace vireloc::internal {
namespace {

struct CameraBoxResidual {
  CameraBoxResidual(const Eigen::Matrix3d& K, const Eigen::Matrix4d& X_WO, const BoxPx& box,
                    EdgeMask mask, const Eigen::Vector3d& axes)
      : K(K), X_WO(X_WO), mask(mask), axes(axes) {
    target[0] = box.x_min_px;
    target[1] = box.y_min_px;
    target[2] = box.x_max_px;
    target[3] = box.y_max_px;
  }

  template <typename T>
  bool operator()(const T* rotation_CW, const T* t_CW, T* residuals) const {
    T R[9];  // column-major
    ceres::AngleAxisToRotationMatrix(rotation_CW, R);
    Eigen::Matrix<T, 3, 4> Rt;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) Rt(r, c) = R[3 * c + r];
      Rt(c, 3) = t_CW[c];
    }
    const Eigen::Matrix<T, 3, 4> M = K.cast<T>() * Rt * X_WO.cast<T>();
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

}  // namespace

Result<Pose> RefineCameraPose(const Pose& X_WC, const CameraIntrinsics& k,
                              const std::vector<PoseRefineMatch>& matches,
                              const PoseRefineOptions& options) {
  const Pose X_CW = X_WC.inverse();
  double rotation[3];
  const Eigen::Matrix3d R0 = X_CW.linear();
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R0.data()), rotation);
  double t[3] = {X_CW.translation().x(), X_CW.translation().y(), X_CW.translation().z()};
  Eigen::Matrix3d K;
  K << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1;

  ceres::Problem problem;
  int used = 0;
  for (const PoseRefineMatch& m : matches) {
    if (m.ellipsoid == nullptr || !ProjectEllipsoid(*m.ellipsoid, k, X_WC).ok()) continue;
    const EdgeMask mask = UncutEdges(m.box, k.width_px, k.height_px, options.border_margin_px);
    if (mask.count() == 0) continue;
    auto* cost = new ceres::AutoDiffCostFunction<CameraBoxResidual, 4, 3, 3>(new CameraBoxResidual(
        K, m.ellipsoid->X_WO().matrix(), m.box, mask, m.ellipsoid->semi_axes_m));
    problem.AddResidualBlock(cost, new ceres::HuberLoss(options.huber_px), rotation, t);
    ++used;
  }
  if (used < 3) {
    return Status::Error("camera pose refine: " + std::to_string(used) +
                         " usable matches, need >= 3");
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    return Status::Error("camera pose refine: Ceres found no usable solution: " + summary.message);
  }
  Pose X_CW_refined = Pose::Identity();
  Eigen::Matrix3d R;
  ceres::AngleAxisToRotationMatrix(rotation, ceres::ColumnMajorAdapter3x3(R.data()));
  X_CW_refined.linear() = R;
  X_CW_refined.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return Pose(X_CW_refined.inverse());
}

}  // namespace vireloc::internal
