// The matrices the GL passes draw with, computed in double from the pinhole model
// and poses so the projection matches PinholeModel exactly. Pure Eigen: no GL here,
// which keeps the math testable and shared by any context backend (OSMesa, EGL).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"

namespace vireloc::render {

// Clip-from-camera matrix for the OpenCV camera frame C (x right, y down, z forward).
// GL window row j is image row v = j (so glReadPixels' first row is the image top),
// and window x = u + 0.5, y = v + 0.5 puts pixel (0, 0)'s centre at u = v = 0.
// Depth maps z_C in [near_m, far_m] to NDC [-1, 1]. Flipping y mirrors the winding,
// which is harmless because nothing is culled.
Eigen::Matrix4d ClipFromCamera(const PinholeModel& pinhole);

// Clip-from-world for camera pose X_WC.
Eigen::Matrix4d ClipFromWorld(const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC);

// An orthographic light view along `travel_direction_W` that covers the axis-aligned
// box [min_W, max_W]: maps world points into clip space [-1, 1]^3 of the shadow map.
Eigen::Matrix4d SunClipFromWorld(const Eigen::Vector3d& travel_direction_W,
                                 const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W);

// Shadow-map texture coordinates ([0, 1]^3: s, t, depth) from clip space.
Eigen::Matrix4d TextureFromClip();

// Column-major float copy for glUniformMatrix4fv.
Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m);

}  // namespace vireloc::render
