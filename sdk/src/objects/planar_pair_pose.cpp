// Heading search: for heading t, camera centre c (horizontal) and ranges l_i > 0 solve
// p_i = c + l_i R(t) b_i in the plane, two unknowns less than the four equations of the
// two objects, so l_1, l_2 come from the difference p_1 - p_2 (a 2 x 2 system) and c
// from either. The vertical miss of each bearing at its range is the residual.
#include "objects/planar_pair_pose.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "objects/conic_projection.hpp"

namespace vireloc::internal {
namespace {

struct HeadingFit {
  double yaw_rad = 0.0;
  double miss_m = 0.0;  // RMS height miss of the two bearings
  Eigen::Vector2d camera_xy = Eigen::Vector2d::Zero();
};

Eigen::Matrix2d Rotation2d(double yaw) {
  Eigen::Matrix2d R;
  R << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return R;
}

// Bearings in the base frame (the base's heading still unknown) from the camera centre.
std::optional<HeadingFit> FitHeading(double yaw, const std::array<Eigen::Vector3d, 2>& p_W,
                                     const std::array<Eigen::Vector3d, 2>& b_B, double camera_z_m,
                                     const PlanarPairOptions& o) {
  const Eigen::Matrix2d R = Rotation2d(yaw);
  const Eigen::Vector2d u1 = R * b_B[0].head<2>(), u2 = R * b_B[1].head<2>();
  Eigen::Matrix2d A;
  A.col(0) = u1;
  A.col(1) = -u2;
  if (std::abs(A.determinant()) < 1e-9) return std::nullopt;  // parallel bearings
  const Eigen::Vector2d l = A.inverse() * (p_W[0].head<2>() - p_W[1].head<2>());
  const double range1_m = l.x() * u1.norm(), range2_m = l.y() * u2.norm();
  if (range1_m < o.min_range_m || range2_m < o.min_range_m) return std::nullopt;
  HeadingFit fit;
  fit.yaw_rad = yaw;
  fit.camera_xy = p_W[0].head<2>() - l.x() * u1;
  const double miss1 = camera_z_m + l.x() * b_B[0].z() - p_W[0].z();
  const double miss2 = camera_z_m + l.y() * b_B[1].z() - p_W[1].z();
  fit.miss_m = std::sqrt(0.5 * (miss1 * miss1 + miss2 * miss2));
  return fit;
}

}  // namespace

std::vector<Pose> PlanarPosesFromPair(const std::array<Eigen::Vector3d, 2>& centers_W,
                                      const std::array<Eigen::Vector2d, 2>& pixels,
                                      const CameraIntrinsics& k, const Pose& X_BC,
                                      const PlanarPairOptions& options) {
  std::array<Eigen::Vector3d, 2> b_B;
  for (int i = 0; i < 2; ++i) b_B[i] = X_BC.linear() * PixelRayC(k, pixels[i].x(), pixels[i].y());
  const auto elevation_deg = [](const Eigen::Vector3d& b) {
    return std::atan2(std::abs(b.z()), b.head<2>().norm()) * 180.0 / M_PI;
  };
  if (std::max(elevation_deg(b_B[0]), elevation_deg(b_B[1])) < options.min_elevation_deg) return {};
  // The camera's horizontal offset from the base turns with the base: solved for the
  // camera centre first, the base follows per heading.
  const Eigen::Vector3d t_BC = X_BC.translation();
  const int n = std::max(options.heading_steps, 8);
  std::vector<std::optional<HeadingFit>> fits(n);
  for (int s = 0; s < n; ++s)
    fits[s] = FitHeading(2.0 * M_PI * s / n, centers_W, b_B, t_BC.z(), options);

  std::vector<HeadingFit> minima;
  for (int s = 0; s < n; ++s) {
    const auto& f = fits[s];
    const auto& before = fits[(s + n - 1) % n];
    const auto& after = fits[(s + 1) % n];
    if (!f || f->miss_m > options.max_height_miss_m) continue;
    if ((before && before->miss_m < f->miss_m) || (after && after->miss_m <= f->miss_m)) continue;
    minima.push_back(*f);
  }
  std::sort(minima.begin(), minima.end(),
            [](const HeadingFit& a, const HeadingFit& b) { return a.miss_m < b.miss_m; });
  std::vector<Pose> poses;
  for (const HeadingFit& f : minima) {
    const Eigen::Vector2d base_xy = f.camera_xy - Rotation2d(f.yaw_rad) * t_BC.head<2>();
    poses.push_back(PlanarPose(base_xy.x(), base_xy.y(), f.yaw_rad));
  }
  return poses;
}

}  // namespace vireloc::internal
