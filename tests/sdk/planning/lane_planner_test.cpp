#include <catch2/catch.hpp>

#include "synthetic_maps.hpp"
#include "vireloc/mapping_planner.hpp"

using vireloc::GridMap;
using vireloc::MappingPlanner;
using vireloc::MappingPlannerOptions;

namespace {

// An L-shaped corridor 2 m wide inside a 20 x 20 m block: from (1..3, 1..19) up the
// left side, then along the top (1..19, 17..19).
GridMap LCorridor() {
  GridMap map = vireloc::test::Room(20.0, 20.0, 0.05);
  vireloc::test::FillBox(&map, 3.0, 0.0, 20.0, 17.0);
  return map;
}

bool InCorridor(const Eigen::Vector2d& p) {
  return (p.x() >= 1.0 && p.x() <= 3.0 && p.y() >= 1.0 && p.y() <= 19.0) ||
         (p.x() >= 1.0 && p.x() <= 19.0 && p.y() >= 17.0 && p.y() <= 19.0);
}

}  // namespace

TEST_CASE("Lane planner follows an L corridor from one end to the other") {
  const GridMap map = LCorridor();
  MappingPlannerOptions options;
  options.robot_radius_m = 0.3;
  auto planner = MappingPlanner::Create(map, options);
  REQUIRE(planner.ok());
  const Eigen::Vector2d from(2.0, 1.5), to(18.5, 18.0);
  auto path = planner->PlanLane(from, to);
  REQUIRE(path.ok());
  REQUIRE(path->poses.size() > 10);
  CHECK((path->poses.front().p_W() - from).norm() < 1e-6);
  CHECK((path->poses.back().p_W() - to).norm() < 1e-6);
  for (const auto& pose : path->poses) {
    INFO(pose.x_m << ", " << pose.y_m);
    REQUIRE(InCorridor(pose.p_W()));
    REQUIRE(vireloc::test::NearestObstacleM(map, pose.p_W(), 1.0) >= options.robot_radius_m);
  }
  // Consecutive poses are close: the path is continuous.
  for (std::size_t i = 1; i < path->poses.size(); ++i) {
    CHECK((path->poses[i].p_W() - path->poses[i - 1].p_W()).norm() <= options.pose_spacing_m + 1e-9);
  }
  // Roughly the corridor's centre-line length (16.5 + 16.5 m), not a wandering tree.
  CHECK(path->metrics.length_m > 30.0);
  CHECK(path->metrics.length_m < 40.0);
  CHECK(path->metrics.min_clearance_m >= options.robot_radius_m);
  REQUIRE(path->segments.size() == 1);
  CHECK(path->segments[0].reason == vireloc::SegmentReason::kCorridor);
}

TEST_CASE("Lane planner: the same seed gives the same path") {
  const GridMap map = LCorridor();
  MappingPlannerOptions options;
  options.seed = 42;
  auto planner = MappingPlanner::Create(map, options);
  REQUIRE(planner.ok());
  auto a = planner->PlanLane({2.0, 1.5}, {18.5, 18.0});
  auto b = planner->PlanLane({2.0, 1.5}, {18.5, 18.0});
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a->poses.size() == b->poses.size());
  for (std::size_t i = 0; i < a->poses.size(); ++i) {
    CHECK(a->poses[i].x_m == b->poses[i].x_m);
    CHECK(a->poses[i].y_m == b->poses[i].y_m);
  }
  // A second planner object with the same seed agrees too (no state carried over).
  auto other = MappingPlanner::Create(map, options);
  auto c = other->PlanLane({2.0, 1.5}, {18.5, 18.0});
  REQUIRE(c.ok());
  REQUIRE(c->poses.size() == a->poses.size());
  CHECK(c->poses[c->poses.size() / 2].x_m == a->poses[a->poses.size() / 2].x_m);
}

TEST_CASE("Lane planner reports start/goal in obstacles and unreachable goals as errors") {
  GridMap map = vireloc::test::Room(20.0, 20.0, 0.05);
  vireloc::test::FillBox(&map, 9.9, 0.0, 10.1, 20.0);  // a wall: right half unreachable
  auto planner = MappingPlanner::Create(map, MappingPlannerOptions{});
  REQUIRE(planner.ok());
  auto unreachable = planner->PlanLane({5.0, 5.0}, {15.0, 5.0});
  REQUIRE_FALSE(unreachable.ok());
  CHECK_THAT(unreachable.message(), Catch::Contains("unreachable"));
  auto in_wall = planner->PlanLane({10.0, 5.0}, {5.0, 15.0});
  REQUIRE_FALSE(in_wall.ok());
  CHECK_THAT(in_wall.message(), Catch::Contains("start (10.00, 5.00)"));
  auto goal_in_inflation = planner->PlanLane({5.0, 5.0}, {9.75, 5.0});
  REQUIRE_FALSE(goal_in_inflation.ok());
  CHECK_THAT(goal_in_inflation.message(), Catch::Contains("goal"));
  auto outside = planner->PlanLane({5.0, 5.0}, {50.0, 5.0});
  CHECK_FALSE(outside.ok());
  // A reachable goal in the same map still plans.
  CHECK(planner->PlanLane({5.0, 5.0}, {5.0, 15.0}).ok());
}

TEST_CASE("MappingPlanner rejects bad options with the field name") {
  const GridMap map = vireloc::test::Room(5.0, 5.0);
  MappingPlannerOptions options;
  options.robot_radius_m = -1.0;
  auto planner = MappingPlanner::Create(map, options);
  REQUIRE_FALSE(planner.ok());
  CHECK_THAT(planner.message(), Catch::Contains("robot_radius_m"));
  CHECK_FALSE(MappingPlanner::Create(GridMap(), MappingPlannerOptions{}).ok());
}
