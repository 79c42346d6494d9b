// Closed-form projection of an ellipsoid to the box of its image ellipse, templated
// so Ceres can differentiate it with Jets (the ellipsoid refiner differentiates by
// the ellipsoid, the camera-pose refiner by the camera).
//
// With M = P X_WO (3x4; P = K [R_CW | t_CW]) and Q*_O = diag(a^2, b^2, c^2, -1),
// the dual conic is C* = M Q*_O M^T. A vertical image line x = u is the homogeneous
// line l = (1, 0, -u); it is tangent to the ellipse when l^T C* l = 0, a quadratic
// in u whose two roots are the box's left and right edges (rows likewise).
#pragma once

#include <Eigen/Core>

#include "vireloc/detection.hpp"
#include "vireloc/image.hpp"

namespace vireloc::internal {

// C* = M diag(a^2, b^2, c^2, -1) M^T for the 3x4 matrix M = P X_WO.
template <typename T>
Eigen::Matrix<T, 3, 3> DualConicOf(const Eigen::Matrix<T, 3, 4>& M, const T& a, const T& b,
                                   const T& c) {
  Eigen::Matrix<T, 3, 3> C;
  const T sq[3] = {a * a, b * b, c * c};
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      T v = -M(i, 3) * M(j, 3);
      for (int k = 0; k < 3; ++k) v += sq[k] * M(i, k) * M(j, k);
      C(i, j) = v;
      C(j, i) = v;
    }
  }
  return C;
}

// Box edges {x_min, y_min, x_max, y_max} of the ellipse with dual conic C. Returns
// false when C is no ellipse in front of the camera: C(2,2) must be negative (the
// principal plane misses the ellipsoid) and both discriminants positive. `eps`
// keeps square roots differentiable near degeneracy.
template <typename T>
bool BoxOfDualConic(const Eigen::Matrix<T, 3, 3>& C, T box[4]) {
  using std::sqrt;
  if (!(C(2, 2) < T(0))) return false;
  const T disc_x = C(0, 2) * C(0, 2) - C(0, 0) * C(2, 2);
  const T disc_y = C(1, 2) * C(1, 2) - C(1, 1) * C(2, 2);
  if (!(disc_x > T(0)) || !(disc_y > T(0))) return false;
  const T sx = sqrt(disc_x);
  const T sy = sqrt(disc_y);
  // C(2,2) < 0, so (C02 + s) / C22 is the smaller root.
  box[0] = (C(0, 2) + sx) / C(2, 2);
  box[2] = (C(0, 2) - sx) / C(2, 2);
  box[1] = (C(1, 2) + sy) / C(2, 2);
  box[3] = (C(1, 2) - sy) / C(2, 2);
  return true;
}

// The tight image box (x_min, y_min, x_max, y_max) under P of the cuboid centred at
// `center_W` with half extents `half_m` along the columns of R_WO: the min and max of
// its eight projected corners (the image of the centre plus signed images of the
// scaled axes). False when a corner is not in front of the camera.
template <typename T>
bool BoxOfCuboid(const Eigen::Matrix<double, 3, 4>& P, const Eigen::Matrix<T, 3, 1>& center_W,
                 const Eigen::Matrix<T, 3, 3>& R_WO, const Eigen::Matrix<T, 3, 1>& half_m,
                 T box[4]) {
  const Eigen::Matrix<T, 3, 3> P3 = P.leftCols<3>().cast<T>();
  const Eigen::Matrix<T, 3, 1> x0 = P3 * center_W + P.col(3).cast<T>();
  Eigen::Matrix<T, 3, 1> axis_image[3];
  for (int a = 0; a < 3; ++a) axis_image[a] = P3 * (R_WO.col(a) * half_m[a]);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Matrix<T, 3, 1> x = x0 + (k & 1 ? T(1) : T(-1)) * axis_image[0] +
                                     (k & 2 ? T(1) : T(-1)) * axis_image[1] +
                                     (k & 4 ? T(1) : T(-1)) * axis_image[2];
    if (!(x[2] > T(1e-6))) return false;
    const T u = x[0] / x[2], v = x[1] / x[2];
    if (k == 0 || u < box[0]) box[0] = u;
    if (k == 0 || v < box[1]) box[1] = v;
    if (k == 0 || u > box[2]) box[2] = u;
    if (k == 0 || v > box[3]) box[3] = v;
  }
  return true;
}

// P = K [R_CW | t_CW] as a 3x4 matrix from intrinsics in pixels.
inline Eigen::Matrix<double, 3, 4> ProjectionMatrix(double fx, double fy, double cx, double cy,
                                                    const Eigen::Matrix3d& R_CW,
                                                    const Eigen::Vector3d& t_CW) {
  Eigen::Matrix3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> Rt;
  Rt << R_CW, t_CW;
  return K * Rt;
}

// Unit ray in the camera frame C (x right, y down, z forward) through pixel (u, v).
inline Eigen::Vector3d PixelRayC(const CameraIntrinsics& k, double u_px, double v_px) {
  return Eigen::Vector3d((u_px - k.cx_px) / k.fx_px, (v_px - k.cy_px) / k.fy_px, 1.0).normalized();
}

// Which box edges of a detection are real object boundaries: an edge within
// `margin_px` of the image border may be the border cutting the object off.
struct EdgeMask {
  bool use[4] = {true, true, true, true};  // x_min, y_min, x_max, y_max
  int count() const { return use[0] + use[1] + use[2] + use[3]; }
};

// The edges both masks keep.
inline EdgeMask Both(const EdgeMask& a, const EdgeMask& b) {
  EdgeMask m;
  for (int e = 0; e < 4; ++e) m.use[e] = a.use[e] && b.use[e];
  return m;
}

inline EdgeMask UncutEdges(const BoxPx& box, int width_px, int height_px, double margin_px) {
  EdgeMask m;
  m.use[0] = box.x_min_px > -0.5 + margin_px;
  m.use[1] = box.y_min_px > -0.5 + margin_px;
  m.use[2] = box.x_max_px < width_px - 0.5 - margin_px;
  m.use[3] = box.y_max_px < height_px - 0.5 - margin_px;
  return m;
}

}  // namespace vireloc::internal
