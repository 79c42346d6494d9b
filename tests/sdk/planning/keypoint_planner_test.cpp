#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "synthetic_maps.hpp"
#include "vireloc/mapping_planner.hpp"

using vireloc::GridMap;
using vireloc::MappingPlanner;
using vireloc::MappingPlannerOptions;

namespace {

// Index of the first pose at or after `from` within tolerance of p, or -1.
long FindPose(const vireloc::MappingPath& path, const Eigen::Vector2d& p, std::size_t from) {
  for (std::size_t i = from; i < path.poses.size(); ++i) {
    if ((path.poses[i].p_W() - p).norm() < 1e-6) return static_cast<long>(i);
  }
  return -1;
}

GridMap RoomWithPillar() {
  GridMap map = vireloc::test::Room(20.0, 20.0, 0.05);
  vireloc::test::FillBox(&map, 7.0, 7.0, 13.0, 13.0);
  return map;
}

}  // namespace

TEST_CASE("Key-point planner visits the key points in order around an obstacle, then reversed") {
  const GridMap map = RoomWithPillar();
  MappingPlannerOptions options;
  options.ompl_iterations = 1200;  // open room legs: a smaller budget keeps the test quick
  auto planner = MappingPlanner::Create(map, options);
  REQUIRE(planner.ok());
  const std::vector<Eigen::Vector2d> keypoints = {{3, 3}, {17, 3}, {17, 17}, {3, 17}, {3, 4}};
  auto path = planner->PlanKeyPoints(keypoints, true);
  REQUIRE(path.ok());
  CHECK(path->keypoint_adjustments.empty());
  // Forward round then the reversed one: 0 1 2 3 4 3 2 1 0.
  const std::vector<std::size_t> order = {0, 1, 2, 3, 4, 3, 2, 1, 0};
  std::size_t cursor = 0;
  for (const std::size_t k : order) {
    const long index = FindPose(*path, keypoints[k], cursor);
    INFO("key point " << k);
    REQUIRE(index >= 0);
    cursor = static_cast<std::size_t>(index) + 1;
  }
  for (const auto& pose : path->poses) {
    REQUIRE(vireloc::test::NearestObstacleM(map, pose.p_W(), 1.0) >= 0.3);
  }
  bool saw_reverse = false;
  for (const auto& segment : path->segments) saw_reverse |= segment.reason == vireloc::SegmentReason::kKeyPointReverse;
  CHECK(saw_reverse);
  CHECK(path->metrics.turns >= 6);  // at least the corners of both rounds
}

TEST_CASE("Key points inside the inflation layer move to the nearest safe cell, with the deviation") {
  const GridMap map = RoomWithPillar();
  MappingPlannerOptions options;
  options.robot_radius_m = 0.4;
  auto planner = MappingPlanner::Create(map, options);
  REQUIRE(planner.ok());
  // (6.8, 10): 0.2 m from the pillar's face at x = 7.
  const std::vector<Eigen::Vector2d> keypoints = {{3, 10}, {6.8, 10}, {3, 15}};
  auto path = planner->PlanKeyPoints(keypoints);
  REQUIRE(path.ok());
  REQUIRE(path->keypoint_adjustments.size() == 1);
  const auto& adjustment = path->keypoint_adjustments[0];
  CHECK(adjustment.index == 1);
  CHECK(adjustment.deviation_m > 0.1);
  CHECK(adjustment.deviation_m < 0.4);
  CHECK(adjustment.used_W.x() < 6.8);
  CHECK(vireloc::test::NearestObstacleM(map, adjustment.used_W, 1.0) >= 0.4);
  CHECK(FindPose(*path, adjustment.used_W, 0) >= 0);
}

TEST_CASE("Key-point planner errors: too few points, a point deep in an obstacle") {
  const GridMap map = RoomWithPillar();
  auto planner = MappingPlanner::Create(map, MappingPlannerOptions{});
  REQUIRE(planner.ok());
  CHECK_FALSE(planner->PlanKeyPoints({{3, 3}}).ok());
  auto deep = planner->PlanKeyPoints({{3, 3}, {10, 10}});
  REQUIRE_FALSE(deep.ok());
  CHECK_THAT(deep.message(), Catch::Contains("key point 1"));
}

TEST_CASE("LoadKeyPointsJson reads key points and rejects malformed files") {
  const auto dir = std::filesystem::temp_directory_path() / "vireloc_keypoints_test";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& text) {
    const auto path = dir / "k.json";
    std::ofstream(path) << text;
    return path.string();
  };
  auto good = vireloc::LoadKeyPointsJson(write(R"({"keypoints": [{"x": 1.0, "y": 2.0}, {"x": -3, "y": 4.5}]})"));
  REQUIRE(good.ok());
  REQUIRE(good->size() == 2);
  CHECK((*good)[1].x() == -3.0);
  CHECK((*good)[1].y() == 4.5);
  for (const char* bad : {R"({"keypoints": [{"x": 1.0}, {"x": 1, "y": 2}]})",
                          R"({"keypoints": [{"x": "a", "y": 2}, {"x": 1, "y": 2}]})",
                          R"({"keypoints": [{"x": 1, "y": 2, "z": 0}, {"x": 1, "y": 2}]})",
                          R"({"points": []})", R"({"keypoints": [{"x": 1, "y": 2}]})", "{oops"}) {
    auto result = vireloc::LoadKeyPointsJson(write(bad));
    INFO(bad);
    REQUIRE_FALSE(result.ok());
    CHECK_THAT(result.message(), Catch::Contains("k.json"));
  }
  CHECK_FALSE(vireloc::LoadKeyPointsJson((dir / "missing.json").string()).ok());
}
