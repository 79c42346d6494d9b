#include <catch2/catch.hpp>

#include <random>

#include "planning/inflation_layer.hpp"
#include "synthetic_maps.hpp"

using vireloc::GridCell;
using vireloc::internal::InflationLayer;
using vireloc::internal::InflationOptions;

TEST_CASE("InflationLayer clearance is a conservative distance to the nearest obstacle") {
  vireloc::GridMap map = vireloc::test::Room(6.0, 4.0, 0.05);
  vireloc::test::FillDisc(&map, 3.0, 2.0, 0.4);
  const InflationLayer layer(map, InflationOptions{0.3, 0.5, true});
  for (int row = 0; row < map.height_cells(); row += 7) {
    for (int col = 0; col < map.width_cells(); col += 7) {
      const GridCell cell{col, row};
      const Eigen::Vector2d c = map.CellCenter(cell);
      const double brute = vireloc::test::NearestObstacleM(map, c, 3.0);
      // Centre-to-centre distance minus one cell, never more than the truth.
      CHECK(layer.ClearanceM(cell) <= brute + 1e-6);
      CHECK(layer.ClearanceM(cell) >= std::min(brute, 3.0) - 0.05 - 0.02);
      if (layer.IsSafe(cell)) CHECK(brute >= 0.3);
    }
  }
  // Cost: lethal inside, decays beyond the radius.
  CHECK(layer.Cost(Eigen::Vector2d(3.0, 2.0)) == 1.0);
  CHECK(layer.Cost(Eigen::Vector2d(3.0, 2.0 + 0.4 + 0.4)) > layer.Cost(Eigen::Vector2d(3.0, 2.0 + 0.4 + 1.0)));
  CHECK(layer.Cost(Eigen::Vector2d(1.0, 2.0)) < 0.5);
  CHECK_FALSE(layer.SegmentSafe(Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(5.0, 2.0)));
  CHECK(layer.SegmentSafe(Eigen::Vector2d(1.0, 0.8), Eigen::Vector2d(5.0, 0.8)));
}

TEST_CASE("InflationLayer finds components and the nearest safe cell") {
  vireloc::GridMap map = vireloc::test::Room(6.0, 4.0, 0.05);
  vireloc::test::FillBox(&map, 2.9, 0.0, 3.1, 4.0);  // a wall splitting the room
  const InflationLayer layer(map, InflationOptions{0.3, 0.5, true});
  CHECK(layer.Component(Eigen::Vector2d(1.0, 2.0)) >= 0);
  CHECK(layer.Component(Eigen::Vector2d(1.0, 2.0)) != layer.Component(Eigen::Vector2d(5.0, 2.0)));
  const auto cell = layer.NearestSafeCell(Eigen::Vector2d(2.95, 2.0), 2.0);
  REQUIRE(cell.has_value());
  const Eigen::Vector2d moved = map.CellCenter(*cell);
  CHECK(layer.IsSafe(moved));
  CHECK(vireloc::test::NearestObstacleM(map, moved, 2.0) >= 0.3);
  CHECK((moved - Eigen::Vector2d(2.95, 2.0)).norm() < 0.6);
}

TEST_CASE("SegmentSafe agrees with dense sampling and is consistent for sub-segments") {
  vireloc::GridMap map = vireloc::test::Room(8.0, 8.0, 0.05);
  vireloc::test::FillDisc(&map, 3.0, 3.0, 0.7);
  vireloc::test::FillBox(&map, 5.0, 1.0, 5.3, 6.0);
  const InflationLayer layer(map, InflationOptions{0.3, 0.5, true});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(0.2, 7.8);
  int safe_count = 0, unsafe_count = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector2d a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const bool safe = layer.SegmentSafe(a, b);
    bool sampled_safe = true;
    for (int k = 0; k <= 2000; ++k) sampled_safe &= layer.IsSafe(Eigen::Vector2d(a + (b - a) * (k / 2000.0)));
    if (!sampled_safe) CHECK_FALSE(safe);  // sampling found a bad point: traversal must too
    if (safe) {
      ++safe_count;
      const Eigen::Vector2d m = a + (b - a) * 0.37;
      CHECK(layer.SegmentSafe(a, m));
      CHECK(layer.SegmentSafe(m, b));
    } else {
      ++unsafe_count;
    }
  }
  CHECK(safe_count > 20);
  CHECK(unsafe_count > 20);
}
