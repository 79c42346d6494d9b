#include "sim/world/floor_plan_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

constexpr double kLaneHeight_m = 0.01;  // above the ground so the road wins the depth test

void AddQuad(render::Mesh& mesh, const std::array<Eigen::Vector3d, 4>& corners,
             const std::array<Eigen::Vector2d, 4>& uvs, const Eigen::Vector3d& normal) {
  const auto base = static_cast<std::uint32_t>(mesh.positions_W.size());
  for (int i = 0; i < 4; ++i) {
    mesh.positions_W.push_back(corners[i].cast<float>());
    mesh.normals_W.push_back(normal.cast<float>());
    mesh.uvs.push_back(uvs[i].cast<float>());
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
}

std::array<Eigen::Vector2d, 4> FootprintCorners(const OrientedBox& box) {
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Eigen::Vector2d ax(c, s), ay(-s, c);
  const Eigen::Vector2d hx = 0.5 * box.size_m.x() * ax, hy = 0.5 * box.size_m.y() * ay;
  // Counter-clockwise seen from above.
  return {box.center_m - hx - hy, box.center_m + hx - hy, box.center_m + hx + hy,
          box.center_m - hx + hy};
}

void AddTop(render::Mesh& mesh, const OrientedBox& box, double tile_m) {
  const auto corners = FootprintCorners(box);
  std::array<Eigen::Vector3d, 4> top;
  std::array<Eigen::Vector2d, 4> uv;
  for (int i = 0; i < 4; ++i) {
    top[i] = Eigen::Vector3d(corners[i].x(), corners[i].y(), box.z_max_m());
    uv[i] = corners[i] / tile_m;
  }
  AddQuad(mesh, top, uv, Eigen::Vector3d::UnitZ());
}

void AddBox(render::Mesh& mesh, const OrientedBox& box, double tile_m, bool with_top) {
  const auto corners = FootprintCorners(box);
  const double z0 = box.z_min_m, z1 = box.z_max_m();
  double perimeter_m = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = corners[i], b = corners[(i + 1) % 4];
    const double length_m = (b - a).norm();
    const Eigen::Vector2d edge = (b - a) / length_m;
    const Eigen::Vector3d normal(edge.y(), -edge.x(), 0.0);
    const double u0 = perimeter_m / tile_m, u1 = (perimeter_m + length_m) / tile_m;
    AddQuad(mesh,
            {Eigen::Vector3d(a.x(), a.y(), z0), Eigen::Vector3d(b.x(), b.y(), z0),
             Eigen::Vector3d(b.x(), b.y(), z1), Eigen::Vector3d(a.x(), a.y(), z1)},
            {Eigen::Vector2d(u0, z0 / tile_m), Eigen::Vector2d(u1, z0 / tile_m),
             Eigen::Vector2d(u1, z1 / tile_m), Eigen::Vector2d(u0, z1 / tile_m)},
            normal);
    perimeter_m += length_m;
  }
  if (with_top) AddTop(mesh, box, tile_m);
}

bool PointInTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c) {
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return (u.x() - o.x()) * (v.y() - o.y()) - (u.y() - o.y()) * (v.x() - o.x());
  };
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

std::vector<OrientedBox> WallBoxes(const Wall& wall) {
  const Eigen::Vector2d delta = wall.to_m - wall.from_m;
  const double length_m = delta.norm();
  const Eigen::Vector2d direction = delta / length_m;
  const double yaw_rad = std::atan2(direction.y(), direction.x());
  auto piece = [&](double from_along_m, double to_along_m, double z_min_m, double z_max_m) {
    OrientedBox box;
    box.center_m = wall.from_m + direction * (0.5 * (from_along_m + to_along_m));
    box.yaw_rad = yaw_rad;
    box.size_m = Eigen::Vector3d(to_along_m - from_along_m, wall.thickness_m, z_max_m - z_min_m);
    box.z_min_m = z_min_m;
    return box;
  };
  std::vector<WallOpening> openings = wall.openings;
  std::sort(openings.begin(), openings.end(),
            [](const WallOpening& a, const WallOpening& b) { return a.along_m < b.along_m; });
  std::vector<OrientedBox> boxes;
  double cursor_m = 0.0;
  for (const WallOpening& opening : openings) {
    const double left_m = std::max(cursor_m, opening.along_m - opening.width_m / 2);
    const double right_m = std::min(length_m, opening.along_m + opening.width_m / 2);
    if (left_m - cursor_m > 1e-3) boxes.push_back(piece(cursor_m, left_m, 0.0, wall.height_m));
    if (right_m > left_m && wall.height_m - opening.height_m > 1e-3) {
      boxes.push_back(piece(left_m, right_m, opening.height_m, wall.height_m));
    }
    cursor_m = std::max(cursor_m, right_m);
  }
  if (length_m - cursor_m > 1e-3) boxes.push_back(piece(cursor_m, length_m, 0.0, wall.height_m));
  return boxes;
}

OrientedBox BlockBox(const Block& block) {
  OrientedBox box;
  box.center_m = block.center_m;
  box.yaw_rad = block.yaw_deg * kPi / 180.0;
  box.size_m = block.size_m;
  return box;
}

render::Mesh BoxTopMesh(const OrientedBox& box, double tile_m) {
  render::Mesh mesh;
  AddTop(mesh, box, tile_m);
  return mesh;
}

render::Mesh BoxesMesh(const std::vector<OrientedBox>& boxes, double tile_m, bool with_top) {
  render::Mesh mesh;
  for (const OrientedBox& box : boxes) AddBox(mesh, box, tile_m, with_top);
  return mesh;
}

double SignedArea2(const std::vector<Eigen::Vector2d>& polygon_m) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon_m.size(); ++i) {
    const Eigen::Vector2d& a = polygon_m[i];
    const Eigen::Vector2d& b = polygon_m[(i + 1) % polygon_m.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon_m, const Eigen::Vector2d& p_m) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon_m.size() - 1; i < polygon_m.size(); j = i++) {
    const Eigen::Vector2d& a = polygon_m[i];
    const Eigen::Vector2d& b = polygon_m[j];
    if ((a.y() > p_m.y()) != (b.y() > p_m.y()) &&
        p_m.x() < (b.x() - a.x()) * (p_m.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

std::vector<std::uint32_t> TriangulatePolygon(const std::vector<Eigen::Vector2d>& polygon_m) {
  std::vector<std::uint32_t> remaining(polygon_m.size());
  for (std::size_t i = 0; i < remaining.size(); ++i) remaining[i] = static_cast<std::uint32_t>(i);
  if (SignedArea2(polygon_m) < 0) std::reverse(remaining.begin(), remaining.end());
  std::vector<std::uint32_t> triangles;
  std::size_t guard = 0;
  while (remaining.size() > 3 && guard++ < polygon_m.size() * polygon_m.size()) {
    const std::size_t n = remaining.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const std::uint32_t ia = remaining[(i + n - 1) % n], ib = remaining[i], ic = remaining[(i + 1) % n];
      const Eigen::Vector2d &a = polygon_m[ia], &b = polygon_m[ib], &c = polygon_m[ic];
      const double convex = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      if (convex <= 1e-12) continue;
      bool empty = true;
      for (std::uint32_t other : remaining) {
        if (other == ia || other == ib || other == ic) continue;
        if (PointInTriangle(polygon_m[other], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      triangles.insert(triangles.end(), {ia, ib, ic});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) break;  // degenerate (collinear or self-crossing): keep what we have
  }
  if (remaining.size() == 3) triangles.insert(triangles.end(), remaining.begin(), remaining.end());
  return triangles;
}

render::Mesh PolygonMesh(const std::vector<Eigen::Vector2d>& polygon_m, double z_m, bool facing_up,
                         double tile_m) {
  render::Mesh mesh;
  const Eigen::Vector3f normal(0.0f, 0.0f, facing_up ? 1.0f : -1.0f);
  for (const Eigen::Vector2d& p : polygon_m) {
    mesh.positions_W.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(z_m));
    mesh.normals_W.push_back(normal);
    mesh.uvs.push_back((p / tile_m).cast<float>());
  }
  mesh.indices = TriangulatePolygon(polygon_m);
  if (!facing_up) {
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
  }
  return mesh;
}

render::Mesh PosterMesh(const Poster& poster) {
  const double facing_rad = poster.facing_deg * kPi / 180.0;
  const Eigen::Vector3d normal(std::cos(facing_rad), std::sin(facing_rad), 0.0);
  // Seen from the front (looking along -normal), "right" is -normal x z.
  const Eigen::Vector3d right = (-normal).cross(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d half_w = 0.5 * poster.size_m.x() * right;
  const Eigen::Vector3d half_h = 0.5 * poster.size_m.y() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& c = poster.center_m;
  render::Mesh mesh;
  AddQuad(mesh, {c - half_w - half_h, c + half_w - half_h, c + half_w + half_h, c - half_w + half_h},
          {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)},
          normal);
  return mesh;
}

render::Mesh LaneMesh(const Lane& lane, double tile_m) {
  render::Mesh mesh;
  double along_m = 0.0;
  for (std::size_t i = 0; i + 1 < lane.points_m.size(); ++i) {
    const Eigen::Vector2d a = lane.points_m[i], b = lane.points_m[i + 1];
    const double length_m = (b - a).norm();
    if (length_m < 1e-6) continue;
    const Eigen::Vector2d d = (b - a) / length_m;
    const Eigen::Vector2d side(-d.y(), d.x());
    // Extend by half a width so consecutive strips overlap at bends.
    const Eigen::Vector2d a2 = a - d * lane.width_m / 2, b2 = b + d * lane.width_m / 2;
    const Eigen::Vector2d h = side * lane.width_m / 2;
    auto at = [](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), kLaneHeight_m); };
    const double u0 = (along_m - lane.width_m / 2) / tile_m;
    const double u1 = (along_m + length_m + lane.width_m / 2) / tile_m;
    const double v = lane.width_m / tile_m;
    AddQuad(mesh, {at(a2 - h), at(b2 - h), at(b2 + h), at(a2 + h)},
            {Eigen::Vector2d(u0, 0), Eigen::Vector2d(u1, 0), Eigen::Vector2d(u1, v), Eigen::Vector2d(u0, v)},
            Eigen::Vector3d::UnitZ());
    along_m += length_m;
  }
  return mesh;
}

}  // namespace vireloc::sim
