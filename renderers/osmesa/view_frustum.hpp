// The camera's view volume as six world-frame planes, for culling whole meshes on
// the CPU before they reach GL. Why: llvmpipe transforms, clips and bins every
// vertex of every draw on the calling thread, and most of the office lies behind or
// beside a 62 deg camera; a box test per mesh costs microseconds, while the
// vertices it skips cost milliseconds. The test is conservative (a box is dropped
// only if it lies wholly outside one plane), and GL would have clipped every
// dropped triangle anyway, so the picture is unchanged. Pure Eigen, no GL.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"

namespace vireloc::render {

class ViewFrustum {
 public:
  // The volume GL draws for `pinhole` at pose X_WC: the four image-edge planes
  // through the optical centre (at the pixel borders, u in [-0.5, width - 0.5]) and
  // the near and far planes.
  ViewFrustum(const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC);

  // False only if the axis-aligned world box [min_W, max_W] lies entirely outside
  // the volume (beyond a small margin for float rounding).
  bool MayIntersectBox(const Eigen::Vector3f& min_W, const Eigen::Vector3f& max_W) const;
  // True only if every point of the box lies in front of the near plane (by more than
  // the margin): then GL clips nothing of it at the near plane and the camera is
  // outside it, which is what skipping a closed mesh's back faces needs.
  bool BoxBeyondNearPlane(const Eigen::Vector3f& min_W, const Eigen::Vector3f& max_W) const;

 private:
  // Inward unit normals and offsets: a point p_W is inside when n.dot(p_W) + d >= 0.
  std::array<Eigen::Vector4f, 6> planes_W_;
};

}  // namespace vireloc::render
