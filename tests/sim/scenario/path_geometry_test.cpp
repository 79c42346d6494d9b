#include "sim/scenario/session/path_geometry.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace vireloc::sim {
namespace {

TEST_CASE("an offset path stays parallel at the offset", "[scenario][path]") {
  const Polyline2d path = {{0, 0}, {10, 0}, {10, 10}};
  const auto left_pieces = OffsetPieces(path, 2.0);
  REQUIRE(left_pieces.size() == 1u);  // a 90 deg turn is mitred, in one piece
  const Polyline2d& left = left_pieces[0];
  REQUIRE(left.size() == 3);
  CHECK(left[0].isApprox(Eigen::Vector2d(0, 2)));
  // The corner is mitred: 2 m from both legs (a left turn, so the left side is inside).
  CHECK(left[1].x() == Approx(8.0));
  CHECK(left[1].y() == Approx(2.0));
  CHECK(left[2].isApprox(Eigen::Vector2d(8, 10)));
  const Polyline2d right = OffsetPieces(path, -2.4)[0];
  CHECK(right[1].x() == Approx(12.4));
  CHECK(right[1].y() == Approx(-2.4));
  CHECK(PathLength(path) == Approx(20.0));
}

TEST_CASE("an out-and-back path's offset runs beside both legs, never across", "[scenario][path]") {
  const Polyline2d path = {{-10, 0}, {5, 0}, {-10, 0}};
  const auto pieces = OffsetPieces(path, 2.4);
  REQUIRE(pieces.size() == 2u);
  CHECK(pieces[0].front().isApprox(Eigen::Vector2d(-10, 2.4)));
  CHECK(pieces[0].back().isApprox(Eigen::Vector2d(5, 2.4)));
  CHECK(pieces[1].front().isApprox(Eigen::Vector2d(5, -2.4)));   // left of the way back
  CHECK(pieces[1].back().isApprox(Eigen::Vector2d(-10, -2.4)));
  const auto poses = SamplePosesAlong(pieces, 16);
  REQUIRE(poses.size() == 16u);
  for (const Pose& X_WB : poses) {
    INFO("at " << X_WB.translation().head<2>().transpose());
    CHECK(DistanceToPath(path, X_WB.translation().head<2>()) == Approx(2.4).margin(1e-9));
  }
  // Evenly spread over both legs, heading along each.
  CHECK(poses[0].translation().head<2>().isApprox(Eigen::Vector2d(-10, 2.4)));
  CHECK(poses[15].translation().head<2>().isApprox(Eigen::Vector2d(-10, -2.4)));
  CHECK(YawOf(poses[3]) == Approx(0.0).margin(1e-9));
  CHECK(std::abs(YawOf(poses[12])) == Approx(M_PI));
}

TEST_CASE("poses are spaced evenly with the path's heading", "[scenario][path]") {
  const Polyline2d path = {{0, 0}, {10, 0}, {10, 10}};
  const auto poses = SamplePosesAlong(path, 5);
  REQUIRE(poses.size() == 5);
  CHECK(poses[1].translation().x() == Approx(5.0));
  CHECK(YawOf(poses[1]) == Approx(0.0).margin(1e-12));
  CHECK(poses[3].translation().y() == Approx(5.0));
  CHECK(YawOf(poses[3]) == Approx(M_PI / 2));
  CHECK(poses[4].translation().head<2>().isApprox(Eigen::Vector2d(10, 10)));
  CHECK(PosesEvery(path, 0.5).size() == 41);
}

TEST_CASE("an offset path leaving the map names file, key and value", "[scenario][path]") {
  const Polyline2d path = {{0, 0}, {10, 0}};
  const MapBounds bounds{{-1, -3}, {11, 3}};
  const auto inside = SamplePosesAlong(OffsetPieces(path, 2.4), 6);
  CHECK(CheckOffsetPathInsideMap("s.yaml", 2.4, inside, bounds, nullptr, 0.3).ok());
  const auto outside = SamplePosesAlong(OffsetPieces(path, 3.2), 6);
  const Status status = CheckOffsetPathInsideMap("s.yaml", 3.2, outside, bounds, nullptr, 0.3);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.message(), Catch::Contains("s.yaml: relocalization.offset_m = 3.2"));
  CHECK_THAT(status.message(), Catch::Contains("outside the map bounds"));
  // Inside the bounds but in an obstacle (the world's free-space test says no).
  const FreeSpaceTest wall_at_x5 = [](double x_m, double, double radius_m) { return std::abs(x_m - 5) > radius_m; };
  const Status blocked = CheckOffsetPathInsideMap("s.yaml", 2.4, SamplePosesAlong(OffsetPieces(path, 2.4), 11), bounds,
                                                  wall_at_x5, 0.3);
  REQUIRE_FALSE(blocked.ok());
  CHECK_THAT(blocked.message(), Catch::Contains("inside an obstacle"));
}

TEST_CASE("distance to a path is to its nearest segment point", "[scenario][path]") {
  const Polyline2d path{{0, 0}, {10, 0}, {10, 5}};
  CHECK(DistanceToPath(path, {5, 2}) == Approx(2.0));
  CHECK(DistanceToPath(path, {-3, 4}) == Approx(5.0));  // beyond the first vertex
  CHECK(DistanceToPath(path, {12, 3}) == Approx(2.0));  // beside the second segment
  CHECK(DistanceToPath(path, {10, 0}) == Approx(0.0));
  CHECK(DistanceToPath({{1, 1}}, {4, 5}) == Approx(5.0));  // one vertex: a point
  CHECK(std::isinf(DistanceToPath({}, {0, 0})));
}

}  // namespace
}  // namespace vireloc::sim
