#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "planning/path_builder.hpp"
#include "synthetic_maps.hpp"
#include "vireloc/mapping_planner.hpp"

using vireloc::SegmentReason;
using vireloc::internal::PathBuilder;

TEST_CASE("PathBuilder spaces poses, heads along the path and spins every N metres") {
  PathBuilder builder(0.25, 2.0);
  builder.AppendPolyline({{0, 0}, {5, 0}}, SegmentReason::kCoverageSweep, "lane 0");
  builder.AppendPolyline({{5, 0}, {5, 1}}, SegmentReason::kLaneChange, "change");
  const vireloc::MappingPath path = builder.Finish();
  REQUIRE(!path.poses.empty());
  CHECK(path.poses.front().x_m == 0.0);
  CHECK(path.poses.back().x_m == Approx(5.0));
  CHECK(path.poses.back().y_m == Approx(1.0));
  int spins = 0;
  std::size_t expected_first = 0;
  for (const auto& segment : path.segments) {
    CHECK(segment.first_pose == expected_first);  // segments tile the poses
    expected_first = segment.last_pose + 1;
    if (segment.reason != SegmentReason::kSpin) continue;
    ++spins;
    const auto& p = path.poses[segment.first_pose];
    // A full turn in place: same position, yaw ends where it began.
    CHECK(path.poses[segment.last_pose].x_m == p.x_m);
    CHECK(std::abs(std::remainder(path.poses[segment.last_pose].yaw_rad -
                                  path.poses[segment.first_pose - 1].yaw_rad, 2 * M_PI)) < 1e-9);
  }
  CHECK(expected_first == path.poses.size());
  CHECK(spins == 2);  // after 2 and 4 m; none on the final pose at 6 m
  for (std::size_t i = 1; i < path.poses.size(); ++i) {
    CHECK((path.poses[i].p_W() - path.poses[i - 1].p_W()).norm() <= 0.25 + 1e-9);
  }
  CHECK(path.poses[3].yaw_rad == Approx(0.0));
  const auto& change = path.segments.back();
  CHECK(change.reason == SegmentReason::kLaneChange);
  CHECK(path.poses[change.first_pose].yaw_rad == Approx(M_PI / 2));
}

TEST_CASE("Path metrics: length, turns, rotation and clearance of a known path") {
  const vireloc::GridMap map = vireloc::test::Room(10.0, 10.0, 0.05);
  auto planner = vireloc::MappingPlanner::Create(map, vireloc::MappingPlannerOptions{});
  REQUIRE(planner.ok());
  PathBuilder builder(0.25, 0.0);
  builder.AppendPolyline({{2, 2}, {8, 2}, {8, 8}}, SegmentReason::kCorridor, "L");
  const vireloc::MappingPath path = builder.Finish();
  const vireloc::PathMetrics m = planner->Evaluate(path, 1.0);
  CHECK(m.length_m == Approx(12.0));
  CHECK(m.turns == 1);
  CHECK(m.total_rotation_rad == Approx(M_PI / 2));
  CHECK(m.repeated_length_m == 0.0);
  CHECK(m.min_clearance_m == Approx(1.9).margin(0.06));  // 2 m to the wall face at 0.1 m
  // Covered: a 2 m wide band around 12 m of path in a 9.8 x 9.8 m room.
  CHECK(m.coverage_fraction == Approx((12.0 * 2.0 + M_PI) / (9.8 * 9.8)).epsilon(0.05));
  // Driving the same L back is all repeated (except the first coverage radii).
  PathBuilder twice(0.25, 0.0);
  twice.AppendPolyline({{2, 2}, {8, 2}, {8, 8}, {8, 2}, {2, 2}}, SegmentReason::kCorridor, "L");
  const vireloc::PathMetrics back = planner->Evaluate(twice.Finish(), 1.0);
  CHECK(back.repeated_length_m > 10.0);
  CHECK(back.repeated_length_m <= 12.0);
}

TEST_CASE("PlanMappingPath picks the planner by kind and the JSON holds poses, segments and metrics") {
  const vireloc::GridMap map = vireloc::test::Room(12.0, 8.0, 0.05);
  vireloc::MappingPathRequest request;
  request.planner = vireloc::MappingPlannerKind::kLane;
  CHECK_FALSE(vireloc::PlanMappingPath(map, {}, request).ok());  // lane needs from_W
  request.from_W = Eigen::Vector2d(1.0, 1.0);
  request.to_W = Eigen::Vector2d(11.0, 7.0);
  auto lane = vireloc::PlanMappingPath(map, {}, request);
  REQUIRE(lane.ok());
  auto kind = vireloc::ParseMappingPlannerKind("coverage");
  REQUIRE(kind.ok());
  request.planner = *kind;
  request.coverage.spacing_m = 1.5;
  auto coverage = vireloc::PlanMappingPath(map, {}, request);
  REQUIRE(coverage.ok());
  CHECK((coverage->poses.front().p_W() - Eigen::Vector2d(1.0, 1.0)).norm() < 1e-9);
  CHECK(coverage->metrics.coverage_fraction >= 0.95);
  CHECK_FALSE(vireloc::ParseMappingPlannerKind("zigzag").ok());

  const auto dir = std::filesystem::temp_directory_path() / "vireloc_mapping_path_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "path.json").string();
  REQUIRE(vireloc::SaveMappingPathJson(*coverage, file).ok());
  const auto json = nlohmann::json::parse(std::ifstream(file));
  CHECK(json["frame"] == "map");
  REQUIRE(json["poses"].size() == coverage->poses.size());
  CHECK(json["poses"][5]["x"].get<double>() == coverage->poses[5].x_m);
  CHECK(json["segments"].size() == coverage->segments.size());
  CHECK(json["segments"][1]["reason"] == "coverage_sweep");
  CHECK(json["metrics"]["coverage_fraction"].get<double>() == coverage->metrics.coverage_fraction);
  CHECK(json["metrics"].contains("min_clearance_m"));

  auto planner = vireloc::MappingPlanner::Create(map, {});
  REQUIRE(planner.ok());
  const std::string png = (dir / "path.png").string();
  REQUIRE(planner->SavePicture(*coverage, png).ok());
  CHECK(std::filesystem::file_size(png) > 1000);
}
