// Ellipsoid geometry and its closed-form projection (see conic_projection.hpp).
#include "vireloc/ellipsoid.hpp"

#include <cmath>
#include <string>

#include "objects/conic_projection.hpp"

namespace vireloc {

Pose Ellipsoid::X_WO() const {
  Pose X = Pose::Identity();
  X.linear() = R_WO;
  X.translation() = center_W;
  return X;
}

Eigen::Matrix4d Ellipsoid::DualQuadric_W() const {
  const Eigen::Matrix4d T = X_WO().matrix();
  const Eigen::Vector4d d(semi_axes_m.x() * semi_axes_m.x(), semi_axes_m.y() * semi_axes_m.y(),
                          semi_axes_m.z() * semi_axes_m.z(), -1.0);
  return T * d.asDiagonal() * T.transpose();
}

bool Ellipsoid::Contains(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_O = R_WO.transpose() * (p_W - center_W);
  return p_O.cwiseQuotient(semi_axes_m).squaredNorm() <= 1.0;
}

Result<ProjectedEllipse> ProjectEllipsoid(const Ellipsoid& ellipsoid,
                                          const CameraIntrinsics& k, const Pose& X_WC) {
  if (ellipsoid.Contains(X_WC.translation())) {
    return Status::Error("ProjectEllipsoid: the camera is inside the ellipsoid");
  }
  const Pose X_CW = X_WC.inverse();
  const Eigen::Matrix<double, 3, 4> P = internal::ProjectionMatrix(
      k.fx_px, k.fy_px, k.cx_px, k.cy_px, X_CW.linear(), X_CW.translation());
  const Eigen::Matrix<double, 3, 4> M = P * ellipsoid.X_WO().matrix();
  Eigen::Matrix3d C = internal::DualConicOf<double>(M, ellipsoid.semi_axes_m.x(),
                                                    ellipsoid.semi_axes_m.y(),
                                                    ellipsoid.semi_axes_m.z());
  // C(2,2) = pi^T Q* pi for the principal plane pi: >= 0 when the plane cuts it.
  if (C(2, 2) >= 0.0) {
    return Status::Error("ProjectEllipsoid: the camera's principal plane cuts the ellipsoid");
  }
  if ((X_CW * ellipsoid.center_W).z() <= 0.0) {
    return Status::Error("ProjectEllipsoid: the ellipsoid is behind the camera");
  }
  double b[4];
  if (!internal::BoxOfDualConic<double>(C, b)) {
    return Status::Error("ProjectEllipsoid: the image of the ellipsoid is not an ellipse");
  }
  ProjectedEllipse out;
  out.dual_conic = C / -C(2, 2);
  out.box = BoxPx{b[0], b[1], b[2], b[3]};
  out.center_px = Eigen::Vector2d(C(0, 2) / C(2, 2), C(1, 2) / C(2, 2));
  return out;
}

}  // namespace vireloc
