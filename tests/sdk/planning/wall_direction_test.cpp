// DominantWallDirection on synthetic grids: turned rooms, an L-shaped hall, a round
// room, and grids without walls.
#include "vireloc/wall_direction.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "synthetic_maps.hpp"

namespace vireloc {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// A free rectangle of w x h metres turned by yaw about the grid's centre, walls
// 0.2 m thick, everything outside unknown (as a LiDAR map leaves it).
GridMap TurnedRoom(double w_m, double h_m, double yaw_rad) {
  const double resolution_m = 0.05, side_m = 1.5 * std::hypot(w_m, h_m);
  const int cells = static_cast<int>(side_m / resolution_m);
  GridMap map(cells, cells, resolution_m, -side_m / 2, -side_m / 2, 0.0, GridMap::kUnknown);
  const Eigen::Rotation2Dd R_room(-yaw_rad);
  for (int row = 0; row < cells; ++row) {
    for (int col = 0; col < cells; ++col) {
      const Eigen::Vector2d p = R_room * map.CellCenter(GridCell{col, row});
      const double dx = std::abs(p.x()) - w_m / 2, dy = std::abs(p.y()) - h_m / 2;
      if (dx < 0 && dy < 0) map.set_value(GridCell{col, row}, GridMap::kFree);
      if (std::max(dx, dy) >= 0 && std::max(dx, dy) < 0.2)
        map.set_value(GridCell{col, row}, GridMap::kOccupied);
    }
  }
  return map;
}

// Difference of two wall yaws modulo the quarter turn, in degrees.
double QuarterTurnDifferenceDeg(double a_rad, double b_rad) {
  return std::abs(std::remainder(a_rad - b_rad, M_PI / 2.0)) * kDegPerRad;
}

TEST_CASE("the wall direction of turned rectangular rooms") {
  for (double yaw_deg : {0.0, 17.0, -30.0, 44.0, 100.0}) {
    const auto direction = DominantWallDirection(TurnedRoom(12.0, 7.0, yaw_deg / kDegPerRad));
    REQUIRE(direction.ok());
    INFO("room at " << yaw_deg << " deg: walls at " << direction->yaw_rad * kDegPerRad
                    << " deg, strength " << direction->strength);
    CHECK(QuarterTurnDifferenceDeg(direction->yaw_rad, yaw_deg / kDegPerRad) < 1.5);
    CHECK(direction->yaw_rad >= -M_PI / 4 - 1e-9);
    CHECK(direction->yaw_rad < M_PI / 4);
    CHECK(direction->strength > 0.6);
  }
}

TEST_CASE("the grid's own yaw turns the wall direction in W") {
  GridMap room = test::Room(10.0, 6.0);
  const GridMap turned(room.width_cells(), room.height_cells(), room.resolution_m(), 0.0, 0.0, 0.3);
  GridMap copy = turned;
  copy.mutable_values() = room.values();
  const auto direction = DominantWallDirection(copy);
  REQUIRE(direction.ok());
  CHECK(QuarterTurnDifferenceDeg(direction->yaw_rad, 0.3) < 0.5);
}

TEST_CASE("an L-shaped hall with pillars still has its walls' direction") {
  GridMap hall = test::Room(30.0, 30.0);
  test::FillBox(&hall, 15.0, 15.0, 30.0, 30.0);  // the L's missing quarter
  for (double x = 4.0; x < 14.0; x += 4.0) test::FillBox(&hall, x, 4.0, x + 0.5, 4.5);
  const auto direction = DominantWallDirection(hall);
  REQUIRE(direction.ok());
  CHECK(QuarterTurnDifferenceDeg(direction->yaw_rad, 0.0) < 0.5);
  CHECK(direction->strength > 0.6);
}

TEST_CASE("a round room has no dominant wall direction") {
  GridMap round(400, 400, 0.05, -10.0, -10.0, 0.0, GridMap::kOccupied);
  for (int row = 0; row < 400; ++row) {
    for (int col = 0; col < 400; ++col) {
      if (round.CellCenter(GridCell{col, row}).norm() < 8.0)
        round.set_value(GridCell{col, row}, GridMap::kFree);
    }
  }
  const auto direction = DominantWallDirection(round);
  REQUIRE(direction.ok());
  INFO("strength " << direction->strength);
  CHECK(direction->strength < 0.15);
}

TEST_CASE("grids without walls or invalid grids are errors, not directions") {
  const auto all_free = DominantWallDirection(GridMap(50, 50, 0.05, 0.0, 0.0, 0.0, GridMap::kFree));
  CHECK_FALSE(all_free.ok());
  CHECK_THAT(all_free.message(), Catch::Contains("no outline of occupied cells"));
  const auto invalid = DominantWallDirection(GridMap(0, 10, 0.05));
  CHECK_FALSE(invalid.ok());
  CHECK_THAT(invalid.message(), Catch::Contains("DominantWallDirection"));
}

}  // namespace
}  // namespace vireloc
