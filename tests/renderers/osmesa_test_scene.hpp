// Analytic test geometry for the OsmesaCamera tests: planar quads built in the test,
// a ray caster over them (the ground truth the rendered ids and depths are compared
// with), the camera pose used throughout, and the camera made on them.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "renderers/osmesa/osmesa_camera.hpp"

namespace vireloc::render::testing {

// A parallelogram corner + s * edge_u + t * edge_v, s, t in [0, 1].
struct Quad {
  Eigen::Vector3d corner_W;
  Eigen::Vector3d edge_u_W;
  Eigen::Vector3d edge_v_W;
  std::uint32_t instance_id = 1;
};

// Adds the quad as two triangles with uv (0,0) at the corner, (1,0) along edge_u and
// (0,1) along edge_v, so with edge_u to the image right and edge_v up a texture
// shows upright.
inline void AddQuad(SceneGeometry& scene, const Quad& quad, int material) {
  Mesh mesh;
  const Eigen::Vector3d c = quad.corner_W, u = quad.edge_u_W, v = quad.edge_v_W;
  mesh.positions_W = {c.cast<float>(), (c + u).cast<float>(), (c + u + v).cast<float>(),
                      (c + v).cast<float>()};
  const Eigen::Vector3f n = u.cross(v).normalized().cast<float>();
  mesh.normals_W = {n, n, n, n};
  mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.material = material;
  mesh.instance_id = quad.instance_id;
  scene.meshes.push_back(mesh);
}

struct Hit {
  std::uint32_t instance_id = kNoInstance;
  double depth_m = 0.0;
};

// Casts the ray of pixel (u, v) (pixel centres at integers) against `quads`.
inline Hit CastPixel(const std::vector<Quad>& quads, const PinholeModel& pinhole,
                     const Eigen::Isometry3d& X_WC, double u_px, double v_px) {
  const Eigen::Vector3d d_C((u_px - pinhole.cx_px) / pinhole.fx_px,
                            (v_px - pinhole.cy_px) / pinhole.fy_px, 1.0);
  const Eigen::Vector3d origin_W = X_WC.translation();
  const Eigen::Vector3d d_W = X_WC.linear() * d_C;
  Hit best;
  for (const Quad& quad : quads) {
    // origin + s d = corner + a u + b v  ->  [d, -u, -v] (s, a, b) = corner - origin
    Eigen::Matrix3d A;
    A << d_W, -quad.edge_u_W, -quad.edge_v_W;
    if (std::abs(A.determinant()) < 1e-12) continue;
    const Eigen::Vector3d sab = A.fullPivLu().solve(quad.corner_W - origin_W);
    const double s = sab[0];  // z_C depth, since d_C.z() == 1
    if (sab[1] < 0 || sab[1] > 1 || sab[2] < 0 || sab[2] > 1) continue;
    if (s < pinhole.near_m || s > pinhole.far_m) continue;
    if (best.instance_id == kNoInstance || s < best.depth_m) best = Hit{quad.instance_id, s};
  }
  return best;
}

// Camera at `position_W` looking along world +x (z up), turned by yaw about world z
// and pitched down by `pitch_down_rad`. C is OpenCV: x right, y down, z forward.
inline Eigen::Isometry3d LookAlongX(const Eigen::Vector3d& position_W, double yaw_rad,
                                    double pitch_down_rad) {
  Eigen::Matrix3d R_W_level;  // columns: x_C, y_C, z_C in W when looking along +x
  R_W_level << 0, 0, 1,  //
      -1, 0, 0,          //
      0, -1, 0;
  const Eigen::Matrix3d R_WC = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                               R_W_level *
                               Eigen::AngleAxisd(-pitch_down_rad, Eigen::Vector3d::UnitX());
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = position_W;
  return X_WC;
}

// Projects p_W with the pinhole model: (u, v) in pixels, pixel centres at integers.
inline Eigen::Vector2d Project(const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC,
                               const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  return {pinhole.fx_px * p_C.x() / p_C.z() + pinhole.cx_px,
          pinhole.fy_px * p_C.y() / p_C.z() + pinhole.cy_px};
}

// A pinhole with unequal focal lengths and an off-centre principal point, so swapped
// axes or a half-pixel offset show up.
inline PinholeModel TestPinhole() {
  PinholeModel pinhole;
  pinhole.width_px = 320;
  pinhole.height_px = 240;
  pinhole.fx_px = 260.0;
  pinhole.fy_px = 250.0;
  pinhole.cx_px = 157.3;
  pinhole.cy_px = 121.8;
  pinhole.near_m = 0.1;
  pinhole.far_m = 50.0;
  return pinhole;
}

inline Material Matte(const Eigen::Vector3f& diffuse_rgb) {
  Material material;
  material.diffuse_rgb = diffuse_rgb;
  return material;
}

// Lighting that shows albedo unchanged: ambient 1, no sun, no lamps, no noise.
inline Lighting FlatLighting() {
  Lighting lighting;
  lighting.ambient_rgb = {1.0f, 1.0f, 1.0f};
  lighting.sun_enabled = false;
  lighting.sensor_noise = false;
  return lighting;
}

// A camera on `scene` with a small shadow map (the tests' scenes are a few metres).
inline OsmesaCamera MakeCamera(const SceneGeometry& scene, const PinholeModel& pinhole) {
  OsmesaCameraOptions options;
  options.shadow_map_size_px = 512;
  Result<OsmesaCamera> camera = OsmesaCamera::Create(scene, pinhole, options);
  INFO(camera.message());
  REQUIRE(camera.ok());
  return std::move(camera).value();
}

}  // namespace vireloc::render::testing
