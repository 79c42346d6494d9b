// Generated floor-plan geometry has the extents the description says.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/world/floor_plan_mesh.hpp"

using namespace vireloc::sim;

namespace {

struct Extent {
  Eigen::Vector3f low, high;
};

Extent ExtentOf(const vireloc::render::Mesh& mesh) {
  Extent e{Eigen::Vector3f::Constant(1e9f), Eigen::Vector3f::Constant(-1e9f)};
  for (const auto& p : mesh.positions_W) {
    e.low = e.low.cwiseMin(p);
    e.high = e.high.cwiseMax(p);
  }
  return e;
}

double TriangleArea(const vireloc::render::Mesh& mesh, Eigen::Vector3f* summed_normal = nullptr) {
  double area = 0.0;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f a = mesh.positions_W[mesh.indices[t]];
    const Eigen::Vector3f n = (mesh.positions_W[mesh.indices[t + 1]] - a).cross(mesh.positions_W[mesh.indices[t + 2]] - a);
    area += 0.5 * n.norm();
    normal += n;
  }
  if (summed_normal) *summed_normal = normal;
  return area;
}

}  // namespace

TEST_CASE("a straight wall is a box with the wall's length, thickness and height") {
  Wall wall;
  wall.from_m = {1.0, 2.0};
  wall.to_m = {5.0, 2.0};
  wall.thickness_m = 0.2;
  wall.height_m = 2.5;
  const auto boxes = WallBoxes(wall);
  REQUIRE(boxes.size() == 1);
  const auto mesh = BoxesMesh(boxes, 1.0, true);
  const Extent e = ExtentOf(mesh);
  CHECK(e.low.x() == Approx(1.0).margin(1e-5));
  CHECK(e.high.x() == Approx(5.0).margin(1e-5));
  CHECK(e.low.y() == Approx(1.9).margin(1e-5));
  CHECK(e.high.y() == Approx(2.1).margin(1e-5));
  CHECK(e.low.z() == Approx(0.0).margin(1e-5));
  CHECK(e.high.z() == Approx(2.5).margin(1e-5));
  // Four sides and a top: 2 * (4 * 2.5 + 0.2 * 2.5) + 4 * 0.2 square metres.
  CHECK(TriangleArea(mesh) == Approx(2 * (4.0 * 2.5 + 0.2 * 2.5) + 4.0 * 0.2).epsilon(1e-5));
  // Side normals point away from the wall's centre line.
  for (std::size_t v = 0; v < mesh.positions_W.size(); ++v) {
    const Eigen::Vector3f& p = mesh.positions_W[v];
    const Eigen::Vector3f& n = mesh.normals_W[v];
    const Eigen::Vector3f centre(3.0f, 2.0f, 1.25f);
    CHECK(n.dot(p - centre) > 0.0f);
  }
}

TEST_CASE("a diagonal wall keeps its length and thickness") {
  Wall wall;
  wall.from_m = {0.0, 0.0};
  wall.to_m = {3.0, 4.0};
  wall.thickness_m = 0.3;
  const auto boxes = WallBoxes(wall);
  REQUIRE(boxes.size() == 1);
  CHECK(boxes[0].size_m.x() == Approx(5.0));
  CHECK(boxes[0].size_m.y() == Approx(0.3));
  CHECK(boxes[0].yaw_rad == Approx(std::atan2(4.0, 3.0)));
  CHECK(boxes[0].FootprintDistance({1.5, 2.0}) == Approx(0.0));
  CHECK(boxes[0].FootprintDistance({1.5 - 0.8 * 1.0, 2.0 + 0.6 * 1.0}) == Approx(1.0 - 0.15).margin(1e-9));
}

TEST_CASE("a doorway splits the wall into two pieces and a lintel") {
  Wall wall;
  wall.from_m = {0.0, 0.0};
  wall.to_m = {6.0, 0.0};
  wall.height_m = 3.0;
  wall.openings.push_back({2.0, 1.0, 2.1});
  const auto boxes = WallBoxes(wall);
  REQUIRE(boxes.size() == 3);
  // Left piece [0, 1.5], lintel [1.5, 2.5] above 2.1 m, right piece [2.5, 6].
  CHECK(boxes[0].center_m.x() == Approx(0.75));
  CHECK(boxes[0].size_m.x() == Approx(1.5));
  CHECK(boxes[1].z_min_m == Approx(2.1));
  CHECK(boxes[1].z_max_m() == Approx(3.0));
  CHECK(boxes[1].size_m.x() == Approx(1.0));
  CHECK(boxes[2].center_m.x() == Approx(4.25));
  CHECK(boxes[2].size_m.x() == Approx(3.5));
  const Extent e = ExtentOf(BoxesMesh(boxes, 1.0, true));
  CHECK(e.high.x() == Approx(6.0).margin(1e-5));
  CHECK(e.high.z() == Approx(3.0).margin(1e-5));
}

TEST_CASE("an L-shaped floor triangulates to its area, facing up, and a ceiling faces down") {
  const std::vector<Eigen::Vector2d> l_shape = {{-15, -10}, {15, -10}, {15, 2}, {3, 2}, {3, 10}, {-15, 10}};
  const double area_m2 = 30.0 * 20.0 - 12.0 * 8.0;
  CHECK(SignedArea2(l_shape) / 2 == Approx(area_m2));
  Eigen::Vector3f summed;
  const auto floor = PolygonMesh(l_shape, 0.0, true, 2.0);
  CHECK(floor.indices.size() == 3 * (l_shape.size() - 2));
  CHECK(TriangleArea(floor, &summed) == Approx(area_m2));
  CHECK(summed.z() > 0.0f);
  const auto ceiling = PolygonMesh(l_shape, 6.0, false, 2.0);
  CHECK(TriangleArea(ceiling, &summed) == Approx(area_m2));
  CHECK(summed.z() < 0.0f);
  CHECK(ExtentOf(ceiling).low.z() == Approx(6.0));
  // The cut-out corner is outside; the inner corner region inside.
  CHECK_FALSE(PolygonContains(l_shape, {10.0, 6.0}));
  CHECK(PolygonContains(l_shape, {0.0, 0.0}));
  // Clockwise input gives the same triangles' area.
  auto reversed = l_shape;
  std::reverse(reversed.begin(), reversed.end());
  CHECK(TriangleArea(PolygonMesh(reversed, 0.0, true, 1.0)) == Approx(area_m2));
}

TEST_CASE("a poster faces where it says, with u to the right as seen from the front") {
  Poster poster;
  poster.center_m = {2.0, 0.0, 1.5};
  poster.facing_deg = 180.0;  // hung on a wall at x > 2, seen from the origin
  poster.size_m = {1.2, 0.8};
  const auto mesh = PosterMesh(poster);
  REQUIRE(mesh.positions_W.size() == 4);
  for (const auto& n : mesh.normals_W) CHECK(n.x() == Approx(-1.0f));
  const Extent e = ExtentOf(mesh);
  CHECK(e.high.y() - e.low.y() == Approx(1.2f));
  CHECK(e.high.z() - e.low.z() == Approx(0.8f));
  // Seen from the origin looking along +x, "right" is -y: u = 1 at y = -0.6.
  for (std::size_t v = 0; v < 4; ++v) {
    if (mesh.uvs[v].x() > 0.5f) CHECK(mesh.positions_W[v].y() < 0.0f);
  }
}
