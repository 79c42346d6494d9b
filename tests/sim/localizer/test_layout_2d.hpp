// A small asymmetric indoor layout for the 2D localizer tests: a 14 x 10 m room
// with a partition, pillars and a cabinet, as 2D boxes and as Embree-ready
// triangles, plus the helpers to scan it with the real EmbreeLidar.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "renderers/common/scene_geometry.hpp"
#include "renderers/embree/embree_lidar.hpp"
#include "sim/localizer/occupancy_grid_builder_2d.hpp"
#include "sim/rig/lidar_points_from_scan.hpp"

namespace vireloc::testing {

struct Box2D {
  Eigen::Vector2d lo, hi;
};

inline std::vector<Box2D> LayoutBoxes() {
  return {
      {{-0.2, -0.2}, {14.2, 0.0}},  {{-0.2, 10.0}, {14.2, 10.2}},  // south, north walls
      {{-0.2, 0.0}, {0.0, 10.0}},   {{14.0, 0.0}, {14.2, 10.0}},   // west, east walls
      {{5.0, 0.0}, {5.15, 4.0}},                                  // partition from the south
      {{9.0, 6.2}, {14.0, 6.35}},                                 // partition from the east
      {{2.8, 6.8}, {3.2, 7.2}},     {{7.3, 3.0}, {7.7, 3.4}},     // pillars
      {{10.8, 1.8}, {11.2, 2.2}},   {{10.3, 8.3}, {10.7, 8.7}},
      {{1.6, 2.2}, {2.8, 2.8}},                                   // cabinet
  };
}

inline render::Mesh BoxMesh(const Box2D& box, double height_m, std::uint32_t id) {
  render::Mesh mesh;
  for (int corner = 0; corner < 8; ++corner) {
    mesh.positions_W.emplace_back(static_cast<float>((corner & 1) ? box.hi.x() : box.lo.x()),
                                  static_cast<float>((corner & 2) ? box.hi.y() : box.lo.y()),
                                  static_cast<float>((corner & 4) ? height_m : 0.0));
  }
  mesh.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                  2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  mesh.instance_id = id;
  return mesh;
}

inline render::SceneGeometry LayoutGeometry() {
  render::SceneGeometry geometry;
  geometry.materials.emplace_back();
  std::uint32_t id = 1;
  for (const Box2D& box : LayoutBoxes()) geometry.meshes.push_back(BoxMesh(box, 2.5, id++));
  return geometry;
}

// Inside the room and at least clearance_m from every box.
inline bool IsFree(const Eigen::Vector2d& p, double clearance_m) {
  if (p.x() < clearance_m || p.y() < clearance_m || p.x() > 14.0 - clearance_m ||
      p.y() > 10.0 - clearance_m) {
    return false;
  }
  for (const Box2D& box : LayoutBoxes()) {
    if (p.x() > box.lo.x() - clearance_m && p.x() < box.hi.x() + clearance_m &&
        p.y() > box.lo.y() - clearance_m && p.y() < box.hi.y() + clearance_m) {
      return false;
    }
  }
  return true;
}

// The 2D LiDAR of the tests: 360 deg, 0.5 deg, 0.1-30 m, 0.3 m above the base.
inline render::LidarModel TestLidar(double noise_sigma_m, double dropout) {
  render::LidarModel model = render::LidarModel::Planar(360.0, 0.5, 0.1, 30.0);
  model.range_noise_sigma_m = noise_sigma_m;
  model.dropout_probability = dropout;
  return model;
}

inline Pose TestX_BL() {
  Pose X_BL = Pose::Identity();
  X_BL.translation() = Eigen::Vector3d(0.12, -0.05, 0.3);
  return X_BL;
}

inline LidarPoints ScanAt(const render::EmbreeLidar& lidar, const render::LidarModel& model,
                          const Pose& X_WB, std::uint64_t seed) {
  const Pose X_BL = TestX_BL();
  return sim::ToLidarPoints(lidar.Scan(model, X_WB * X_BL, seed), X_BL, 0.0);
}

// The map a mapping session would make: scans every 0.8 m over the free space.
inline GridMap BuildLayoutMap(const render::EmbreeLidar& lidar) {
  sim::OccupancyGridBuilder2D builder{sim::OccupancyGridOptions2D{}};
  const render::LidarModel model = TestLidar(0.01, 0.0);
  std::uint64_t seed = 100;
  for (double x = 0.6; x < 14.0; x += 0.8) {
    for (double y = 0.6; y < 10.0; y += 0.8) {
      if (!IsFree({x, y}, 0.4)) continue;
      const Pose X_WB = PlanarPose(x, y, 0.1 * x);
      builder.AddScan(X_WB, ScanAt(lidar, model, X_WB, seed++));
    }
  }
  auto map = builder.Build();
  return map.ok() ? *map : GridMap();
}

}  // namespace vireloc::testing
