// The planner's size limits (issue 20): inputs beyond them fail at once, naming the
// limit, instead of planning for minutes or exhausting memory.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "synthetic_maps.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc {

TEST_CASE("a grid of more than kMaxPlanningCells is refused before any planning") {
  // 5001 x 5001 = 25,010,001 cells: just over the limit; 5000 x 5000 is at it.
  const GridMap over(5001, 5001, 0.05);
  auto refused = MappingPlanner::Create(over, {});
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(refused.message(), Catch::Contains("25010001 cells"));
  CHECK_THAT(refused.message(), Catch::Contains("kMaxPlanningCells"));
  const GridMap at_limit(5000, 5000, 0.05);
  CHECK(MappingPlanner::Create(at_limit, {}).ok());
}

TEST_CASE("more than kMaxKeyPoints key points are refused by the planner and the file reader") {
  const GridMap map = test::Room(10.0, 10.0, 0.1);
  auto planner = MappingPlanner::Create(map, {});
  REQUIRE(planner.ok());
  std::vector<Eigen::Vector2d> many(kMaxKeyPoints + 1, Eigen::Vector2d(5.0, 5.0));
  auto refused = planner->PlanKeyPoints(many);
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(refused.message(), Catch::Contains("kMaxKeyPoints"));

  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "vireloc_too_many_keypoints.json";
  {
    std::ofstream out(file);
    out << "{\"keypoints\": [";
    for (std::size_t i = 0; i <= kMaxKeyPoints; ++i)
      out << (i ? "," : "") << "{\"x\": 1, \"y\": 2}";
    out << "]}";
  }
  auto loaded = LoadKeyPointsJson(file.string());
  REQUIRE_FALSE(loaded.ok());
  CHECK_THAT(loaded.message(), Catch::Contains(file.string()));
  CHECK_THAT(loaded.message(), Catch::Contains("at most 1000"));
  std::filesystem::remove(file);
}

TEST_CASE("coverage with more than kMaxCoverageLanes sweep lines is refused") {
  // 20 cells of 10 m: a 200 m room. At 1 cm spacing that would be 20,000 lanes.
  GridMap coarse(20, 20, 10.0);
  auto planner = MappingPlanner::Create(coarse, {});
  REQUIRE(planner.ok());
  CoverageOptions options;
  options.spacing_m = 0.01;
  auto refused = planner->PlanCoverage(options);
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(refused.message(), Catch::Contains("kMaxCoverageLanes"));
  CHECK_THAT(refused.message(), Catch::Contains("200.0"));
}

}  // namespace vireloc
