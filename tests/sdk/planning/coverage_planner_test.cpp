#include <catch2/catch.hpp>

#include "synthetic_maps.hpp"
#include "vireloc/mapping_planner.hpp"

using vireloc::CoverageOptions;
using vireloc::GridMap;
using vireloc::MappingPlanner;
using vireloc::MappingPlannerOptions;
using vireloc::SegmentReason;

namespace {

void CheckSafe(const GridMap& map, const vireloc::MappingPath& path, double radius_m) {
  for (const auto& pose : path.poses) {
    INFO(pose.x_m << ", " << pose.y_m);
    REQUIRE(vireloc::test::NearestObstacleM(map, pose.p_W(), 1.0) >= radius_m);
  }
  // Segments between poses too (sampled every half cell).
  for (std::size_t i = 1; i < path.poses.size(); ++i) {
    const Eigen::Vector2d a = path.poses[i - 1].p_W(), b = path.poses[i].p_W();
    const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.025));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
      REQUIRE(vireloc::test::NearestObstacleM(map, p, 1.0) >= radius_m - 0.03);
    }
  }
}

GridMap RoomWithObstacles() {
  GridMap map = vireloc::test::Room(20.0, 20.0, 0.05);
  vireloc::test::FillBox(&map, 4.0, 4.0, 8.0, 6.0);
  vireloc::test::FillBox(&map, 12.0, 10.0, 13.0, 18.0);
  vireloc::test::FillDisc(&map, 6.0, 14.0, 1.5);
  vireloc::test::FillDisc(&map, 15.0, 5.0, 1.0);
  return map;
}

}  // namespace

TEST_CASE("Coverage of an empty 20 x 20 m room reaches 95% of free cells") {
  const GridMap map = vireloc::test::Room(20.0, 20.0, 0.05);
  auto planner = MappingPlanner::Create(map, MappingPlannerOptions{});
  REQUIRE(planner.ok());
  for (const double spacing_m : {1.0, 1.5}) {
    CoverageOptions coverage;
    coverage.spacing_m = spacing_m;
    coverage.start_W = Eigen::Vector2d(1.0, 1.0);
    auto path = planner->PlanCoverage(coverage);
    REQUIRE(path.ok());
    INFO("spacing " << spacing_m);
    const double brute = vireloc::test::BruteForceCoverage(map, *path, 0.5 * spacing_m);
    CHECK(brute >= 0.95);
    CHECK(path->metrics.coverage_fraction >= 0.95);
    CHECK(std::abs(path->metrics.coverage_fraction - brute) < 0.02);
    CheckSafe(map, *path, 0.3);
    // One cell: lanes every <= spacing across 19.4 m of reachable width, one turn pair each.
    const int lanes = static_cast<int>(std::ceil((20.0 - 2 * 0.1 - 2 * 0.35) / spacing_m)) + 1;
    int sweeps = 0;
    for (const auto& s : path->segments) sweeps += s.reason == SegmentReason::kCoverageSweep;
    CHECK(sweeps <= lanes + 1);
    CHECK(path->metrics.repeated_length_m < 0.05 * path->metrics.length_m);
    // Area / spacing is the least a sweep path can drive.
    CHECK(path->metrics.length_m > 19.0 * 19.0 / spacing_m * 0.9);
    CHECK(path->metrics.length_m < 19.0 * 19.0 / spacing_m * 1.3);
  }
}

TEST_CASE("Coverage of a room with obstacles reaches 95% and never enters the inflation") {
  const GridMap map = RoomWithObstacles();
  MappingPlannerOptions options;
  options.spin_every_m = 10.0;
  auto planner = MappingPlanner::Create(map, options);
  REQUIRE(planner.ok());
  CoverageOptions coverage;
  coverage.spacing_m = 1.5;
  coverage.start_W = Eigen::Vector2d(1.0, 1.0);
  auto path = planner->PlanCoverage(coverage);
  REQUIRE(path.ok());
  CHECK(path->notes.empty());
  const double brute = vireloc::test::BruteForceCoverage(map, *path, 0.75);
  CHECK(brute >= 0.95);
  CheckSafe(map, *path, options.robot_radius_m);
  int transits = 0, spins = 0;
  for (const auto& s : path->segments) {
    transits += s.reason == SegmentReason::kCellTransit;
    spins += s.reason == SegmentReason::kSpin;
  }
  CHECK(transits >= 3);  // obstacles split the room into several cells
  CHECK(spins >= static_cast<int>(path->metrics.length_m / 10.0) - 1);
  CHECK(spins <= static_cast<int>(path->metrics.length_m / 10.0) + 1);
}

TEST_CASE("Coverage is deterministic for a seed and reports a start in an obstacle") {
  const GridMap map = RoomWithObstacles();
  auto planner = MappingPlanner::Create(map, MappingPlannerOptions{});
  REQUIRE(planner.ok());
  CoverageOptions coverage;
  coverage.spacing_m = 1.5;
  auto a = planner->PlanCoverage(coverage);
  auto b = planner->PlanCoverage(coverage);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a->poses.size() == b->poses.size());
  for (std::size_t i = 0; i < a->poses.size(); ++i) REQUIRE(a->poses[i].x_m == b->poses[i].x_m);
  coverage.start_W = Eigen::Vector2d(6.0, 5.0);
  auto bad = planner->PlanCoverage(coverage);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.message(), Catch::Contains("(6.00, 5.00)"));
  coverage.spacing_m = 0.0;
  CHECK_FALSE(planner->PlanCoverage(coverage).ok());
}

TEST_CASE("Coverage skips a closed-off room it cannot reach and covers the rest") {
  GridMap map = vireloc::test::Room(20.0, 10.0, 0.05);
  vireloc::test::FillBox(&map, 14.9, 0.0, 15.1, 10.0);
  auto planner = MappingPlanner::Create(map, MappingPlannerOptions{});
  REQUIRE(planner.ok());
  CoverageOptions coverage;
  coverage.spacing_m = 1.0;
  coverage.start_W = Eigen::Vector2d(2.0, 2.0);
  auto path = planner->PlanCoverage(coverage);
  REQUIRE(path.ok());
  for (const auto& pose : path->poses) REQUIRE(pose.x_m < 15.0);
  CHECK(path->metrics.reachable_coverage_fraction >= 0.98);
  CHECK(path->metrics.coverage_fraction < 0.8);  // the closed room counts as free but unreached
}
