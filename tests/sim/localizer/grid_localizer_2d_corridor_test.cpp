// The 2D localizer in a long corridor whose scans alias along its axis: pillars
// every 4 m on one wall and end walls beyond the LiDAR's range, so a scan matches
// the map equally well shifted by any multiple of 4 m. A guess near the truth must
// give the truth (the matcher's prior on distance from the guess, issue 5), not an
// aliased pose a period away; without the prior the same scans do alias.
#include <catch2/catch.hpp>

#include "sim/localizer/grid_localizer_2d.hpp"
#include "sim/localizer/planar_scan_points.hpp"
#include "sim/localizer/probability_grid_2d.hpp"
#include "sim/localizer/test_layout_2d.hpp"

namespace vireloc::sim {
namespace {

constexpr double kLengthM = 80.0;   // end walls 40 m from the middle: beyond the 30 m range
constexpr double kWidthM = 2.0;
constexpr double kPillarPeriodM = 4.0;

std::vector<testing::Box2D> CorridorBoxes() {
  std::vector<testing::Box2D> boxes = {
      {{-0.2, -0.2}, {kLengthM + 0.2, 0.0}},          // south wall
      {{-0.2, kWidthM}, {kLengthM + 0.2, kWidthM + 0.2}},  // north wall
      {{-0.2, 0.0}, {0.0, kWidthM}},                  // end walls
      {{kLengthM, 0.0}, {kLengthM + 0.2, kWidthM}},
  };
  for (double x = 2.0; x < kLengthM - 1.0; x += kPillarPeriodM) {
    boxes.push_back({{x, 0.0}, {x + 0.3, 0.3}});  // pillars on the south wall
  }
  return boxes;
}

std::unique_ptr<render::EmbreeLidar> CorridorLidar() {
  render::SceneGeometry geometry;
  geometry.materials.emplace_back();
  std::uint32_t id = 1;
  for (const testing::Box2D& box : CorridorBoxes()) {
    geometry.meshes.push_back(testing::BoxMesh(box, 2.5, id++));
  }
  std::string error;
  auto lidar = render::EmbreeLidar::Create(geometry, {}, &error);
  INFO(error);
  REQUIRE(lidar != nullptr);
  return lidar;
}

// Mapped the way a robot maps a corridor: scans every 0.8 m along its centre line.
GridMap CorridorMap(const render::EmbreeLidar& lidar) {
  OccupancyGridBuilder2D builder{OccupancyGridOptions2D{}};
  const render::LidarModel model = testing::TestLidar(0.01, 0.0);
  std::uint64_t seed = 300;
  for (double x = 1.0; x < kLengthM - 0.5; x += 0.8) {
    const Pose X_WB = PlanarPose(x, 1.1, 0.0);
    builder.AddScan(X_WB, testing::ScanAt(lidar, model, X_WB, seed++));
  }
  auto map = builder.Build();
  INFO(map.message());
  REQUIRE(map.ok());
  return *map;
}

struct CorridorCase {
  Pose X_WB_true;
  Pose guess_X_WB;
};

// Truths in the middle third (no end wall in range), guesses 0.6-1.2 m off along
// the axis and a little across and in yaw: an alias lies 2.8-3.4 m from each guess.
std::vector<CorridorCase> CorridorCases() {
  std::vector<CorridorCase> cases;
  const double along_offsets_m[] = {0.8, -1.2, 0.6, -0.9, 1.1, -0.7};
  for (int i = 0; i < 6; ++i) {
    const double x_m = 31.3 + 3.1 * i;
    const double yaw_rad = 0.05 * (i - 2);
    cases.push_back({PlanarPose(x_m, 1.0, yaw_rad),
                     PlanarPose(x_m + along_offsets_m[i], 1.15, yaw_rad + 0.04)});
  }
  return cases;
}

double AlongAxisErrorM(const Pose& a, const Pose& b) {
  return std::abs(a.translation().x() - b.translation().x());
}

}  // namespace

TEST_CASE("corridor: a guess near the truth gives the truth, not an alias", "[grid_localizer_2d]") {
  auto lidar = CorridorLidar();
  const GridMap map = CorridorMap(*lidar);
  auto localizer = GridLocalizer2D::Create(map, {});
  REQUIRE(localizer.ok());
  const render::LidarModel model = testing::TestLidar(0.01, 0.02);
  const std::vector<CorridorCase> cases = CorridorCases();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const LidarPoints scan = testing::ScanAt(*lidar, model, cases[i].X_WB_true, 50 + i);
    auto result = (*localizer)->Localize({cases[i].guess_X_WB}, scan);
    REQUIRE(result.ok());
    INFO("case " << i << " score " << result->score << " reason " << result->reason);
    REQUIRE(result->found);
    CHECK(AlongAxisErrorM(result->X_WB, cases[i].X_WB_true) < 0.1);
    CHECK(AngleBetween(result->X_WB, cases[i].X_WB_true) < 2.0 * 3.14159265358979 / 180.0);
  }
}

TEST_CASE("corridor: without the prior the same scans alias", "[grid_localizer_2d]") {
  // Shows the case above is a real test: the plain maximum lands a period away for
  // some of the same scans, because the window holds two or three equal matches.
  auto lidar = CorridorLidar();
  const GridMap map = CorridorMap(*lidar);
  GridLocalizerOptions2D options;
  options.search.translation_delta_cost_weight = 0.0;
  options.search.rotation_delta_cost_weight = 0.0;
  auto localizer = GridLocalizer2D::Create(map, options);
  REQUIRE(localizer.ok());
  const render::LidarModel model = testing::TestLidar(0.01, 0.02);
  const std::vector<CorridorCase> cases = CorridorCases();
  int aliased = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const LidarPoints scan = testing::ScanAt(*lidar, model, cases[i].X_WB_true, 50 + i);
    auto result = (*localizer)->Localize({cases[i].guess_X_WB}, scan);
    REQUIRE(result.ok());
    REQUIRE(result->found);  // an alias scores as well as the truth: accepted either way
    if (AlongAxisErrorM(result->X_WB, cases[i].X_WB_true) > kPillarPeriodM - 0.5) ++aliased;
  }
  CHECK(aliased >= 1);
}

TEST_CASE("corridor: the prior keeps branch-and-bound exact", "[grid_localizer_2d]") {
  // The pruned search must find the same prior-weighted maximum as scoring every
  // leaf (a one-level pyramid): the block bounds times the block's best prior factor
  // stay upper bounds. A strong prior makes the factor matter within a small window.
  auto lidar = CorridorLidar();
  const GridMap map = CorridorMap(*lidar);
  const GridLocalizerOptions2D defaults;
  const ProbabilityGrid2D grid(map, defaults.floor_probability, defaults.ceiling_probability,
                               defaults.unknown_probability);
  const MaxGridPyramid2D pyramid(grid, 6);
  const MaxGridPyramid2D leaves_only(grid, 1);
  BranchAndBoundOptions2D options;
  options.linear_window_m = 1.5;
  options.angular_window_rad = 0.1;
  options.translation_delta_cost_weight = 0.5;
  options.rotation_delta_cost_weight = 5.0;
  const std::vector<CorridorCase> cases = CorridorCases();
  for (std::size_t i = 0; i < 3; ++i) {
    const LidarPoints scan =
        testing::ScanAt(*lidar, testing::TestLidar(0.01, 0.0), cases[i].X_WB_true, 70 + i);
    const std::vector<Eigen::Vector2d> points_B = PlanarPointsInBase(scan, 30.0, 0.15);
    const Pose& guess = cases[i].guess_X_WB;
    const GridPose2D guess_GB{guess.translation().x() - map.origin_x_m(),
                              guess.translation().y() - map.origin_y_m(), YawOf(guess)};
    const auto pruned =
        MatchBranchAndBound2D(pyramid, map.resolution_m(), points_B, guess_GB, options);
    const auto exhaustive =
        MatchBranchAndBound2D(leaves_only, map.resolution_m(), points_B, guess_GB, options);
    INFO("case " << i);
    REQUIRE(exhaustive.found);
    REQUIRE(pruned.found);
    CHECK(pruned.prior_score == Approx(exhaustive.prior_score).epsilon(1e-6));
    CHECK(pruned.prior_score < pruned.score);  // the prior did cost something
    CHECK(pruned.candidates_scored < exhaustive.candidates_scored / 10);
  }
}

TEST_CASE("negative prior weights are rejected with the field name", "[grid_localizer_2d]") {
  GridLocalizerOptions2D options;
  options.search.translation_delta_cost_weight = -1.0;
  CHECK_THAT(ValidateGridLocalizerOptions(options),
             Catch::Contains("search.translation_delta_cost_weight = -1"));
  options = {};
  options.search.rotation_delta_cost_weight = -0.5;
  CHECK_THAT(ValidateGridLocalizerOptions(options),
             Catch::Contains("search.rotation_delta_cost_weight = -0.5"));
}

}  // namespace vireloc::sim

namespace vireloc::sim {
namespace {

// An L of scan points (body frame) and the same L drawn into a grid at `at_m` with
// occupancy `value` (0..100).
std::vector<Eigen::Vector2d> LPoints() {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 20; ++i) points.emplace_back(0.5 + 0.05 * i, 0.0);
  for (int i = 1; i < 20; ++i) points.emplace_back(0.5, 0.05 * i);
  return points;
}

void DrawL(GridMap& map, const Eigen::Vector2d& at_m, std::int8_t value) {
  for (const Eigen::Vector2d& p : LPoints()) {
    const auto cell = map.WorldToCell(at_m + p);
    REQUIRE(cell.has_value());
    map.set_value(*cell, value);
  }
}

}  // namespace

TEST_CASE("a weak leaf near the guess does not hide a good match farther off", "[grid_localizer_2d]") {
  // At the guess the L matches at probability ~0.56 (below prune_score); 1 m away it
  // matches fully. A strong prior ranks the weak leaf first; it must be skipped.
  GridMap map(160, 160, 0.05, -4.0, -4.0, 0.0, GridMap::kFree);
  DrawL(map, {0.0, 0.0}, 56);
  DrawL(map, {1.0, 0.0}, 100);
  const GridLocalizerOptions2D defaults;
  const ProbabilityGrid2D grid(map, defaults.floor_probability, defaults.ceiling_probability,
                               defaults.unknown_probability);
  const MaxGridPyramid2D pyramid(grid, 5);
  BranchAndBoundOptions2D options;
  options.linear_window_m = 1.5;
  options.angular_window_rad = 0.0;
  options.prune_score = 0.7;
  options.translation_delta_cost_weight = 1.0;
  const GridPose2D guess_GB{4.0, 4.0, 0.0};  // the map origin in grid coordinates
  const auto result = MatchBranchAndBound2D(pyramid, map.resolution_m(), LPoints(), guess_GB, options);
  INFO("best leaf " << result.best_leaf_score << " score " << result.score);
  REQUIRE(result.found);
  CHECK(result.score >= options.prune_score);
  CHECK(result.pose_GB.x_m == Approx(5.0).margin(0.051));
  CHECK(result.pose_GB.y_m == Approx(4.0).margin(0.051));
}

}  // namespace vireloc::sim
