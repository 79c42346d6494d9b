// The 2D localizer stand-in on a map it built itself from EmbreeLidar scans of an
// asymmetric room: converges from seeds metres off, refuses seeds outside its
// window and garbage scans, and survives a PGM + YAML round trip.
#include "sim/localizer/grid_localizer_2d.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "sim/localizer/global_search_2d.hpp"
#include "sim/localizer/test_layout_2d.hpp"

namespace vireloc::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::unique_ptr<render::EmbreeLidar> MakeLidar() {
  std::string error;
  auto lidar = render::EmbreeLidar::Create(testing::LayoutGeometry(), {}, &error);
  INFO(error);
  REQUIRE(lidar != nullptr);
  return lidar;
}

// Built once per process: mapping is the slow part of these tests.
const GridMap& LayoutMap() {
  static const GridMap map = [] {
    auto lidar = MakeLidar();
    return testing::BuildLayoutMap(*lidar);
  }();
  return map;
}

std::unique_ptr<GridLocalizer2D> MakeLocalizer(const GridLocalizerOptions2D& options = {}) {
  auto localizer = GridLocalizer2D::Create(LayoutMap(), options);
  INFO(localizer.message());
  REQUIRE(localizer.ok());
  return std::move(localizer.value());
}

double PositionError(const Pose& a, const Pose& b) {
  return (a.translation().head<2>() - b.translation().head<2>()).norm();
}

}  // namespace

TEST_CASE("the built grid has walls where the layout has walls", "[grid_localizer_2d]") {
  const GridMap& map = LayoutMap();
  REQUIRE(map.Validate().ok());
  CHECK(map.resolution_m() == Approx(0.05));
  // On the partition's west face, in the free middle of the room, far outside.
  const auto wall = map.WorldToCell({4.99, 2.0});
  const auto free = map.WorldToCell({3.5, 4.5});
  REQUIRE(wall.has_value());
  REQUIRE(free.has_value());
  CHECK(map.State(*wall) == CellState::kOccupied);
  CHECK(map.State(*free) == CellState::kFree);
  // Inside the pillar at (3, 7): never seen by any ray.
  CHECK(map.value(*map.WorldToCell({3.0, 7.0})) == GridMap::kUnknown);
}

TEST_CASE("converges from seeds 3-4 m and 15 deg off", "[grid_localizer_2d]") {
  auto lidar = MakeLidar();
  auto localizer = MakeLocalizer();
  const render::LidarModel model = testing::TestLidar(0.01, 0.02);
  const std::vector<Pose> truths = {PlanarPose(2.5, 4.5, 0.3), PlanarPose(11.5, 4.0, -1.2),
                                    PlanarPose(7.0, 8.2, 2.5), PlanarPose(12.0, 8.0, -2.8)};
  const std::vector<Eigen::Vector3d> seed_offsets = {
      {3.0, -2.0, 15.0 * kDeg}, {-2.5, 2.5, -15.0 * kDeg}, {2.0, -3.0, 10.0 * kDeg},
      {-3.2, -1.5, 12.0 * kDeg}};
  for (std::size_t i = 0; i < truths.size(); ++i) {
    const Pose& X_WB = truths[i];
    const Eigen::Vector3d& off = seed_offsets[i];
    const Pose guess = PlanarPose(X_WB.translation().x() + off.x(),
                                  X_WB.translation().y() + off.y(), YawOf(X_WB) + off.z());
    const LidarPoints scan = testing::ScanAt(*lidar, model, X_WB, 7 + i);
    auto result = localizer->Localize({guess}, scan);
    REQUIRE(result.ok());
    INFO("pose " << i << " score " << result->score << " reason " << result->reason);
    REQUIRE(result->found);
    CHECK(result->guess_index == 0);
    CHECK(result->score >= result->min_score);
    CHECK(PositionError(result->X_WB, X_WB) < 0.05);
    CHECK(AngleBetween(result->X_WB, X_WB) < 1.0 * kDeg);
  }
}

TEST_CASE("refuses a seed on the wrong side of the map", "[grid_localizer_2d]") {
  auto lidar = MakeLidar();
  auto localizer = MakeLocalizer();
  const render::LidarModel model = testing::TestLidar(0.01, 0.02);
  const Pose X_WB = PlanarPose(2.5, 5.0, 0.2);
  const LidarPoints scan = testing::ScanAt(*lidar, model, X_WB, 11);
  // 9.5 m east: the true pose is outside the +-5 m window.
  auto result = localizer->Localize({PlanarPose(12.0, 5.0, 0.2)}, scan);
  REQUIRE(result.ok());
  INFO("score " << result->score << " reason " << result->reason);
  CHECK_FALSE(result->found);
  CHECK(result->score < result->min_score);
  CHECK(result->guesses_tried == 1);
  CHECK_THAT(result->reason, Catch::Contains("min_score"));
}

TEST_CASE("the global search finds the pose with no guess at all, at any heading",
          "[grid_localizer_2d][global]") {
  auto lidar = MakeLidar();
  auto global = GlobalSearch2D::Create(LayoutMap(), GridLocalizerOptions2D{});
  REQUIRE(global.ok());
  const render::LidarModel model = testing::TestLidar(0.01, 0.02);
  // Poses the seeded localizer above cannot reach from a far guess: other side, turned.
  for (const Pose& X_WB :
       {PlanarPose(2.5, 5.0, 0.2), PlanarPose(12.0, 4.0, 2.8), PlanarPose(7.0, 6.5, -1.9)}) {
    const LidarPoints scan = testing::ScanAt(*lidar, model, X_WB, 17);
    auto result = global->Localize(scan);
    REQUIRE(result.ok());
    INFO("true " << X_WB.translation().transpose() << " score " << result->score << " reason "
                 << result->reason);
    REQUIRE(result->found);
    CHECK(PositionError(result->X_WB, X_WB) < 0.1);
    CHECK(AngleBetween(result->X_WB, X_WB) < 2.0 * kDeg);
    CHECK(result->guess_index == -1);  // it was given no guess
  }
}

TEST_CASE("tries guesses in order and reports the first accepted", "[grid_localizer_2d]") {
  auto lidar = MakeLidar();
  auto localizer = MakeLocalizer();
  const Pose X_WB = PlanarPose(11.0, 4.5, 1.0);
  const LidarPoints scan = testing::ScanAt(*lidar, testing::TestLidar(0.01, 0.0), X_WB, 5);
  const std::vector<Pose> guesses = {PlanarPose(1.0, 8.5, 0.0), PlanarPose(2.0, 1.0, 2.0),
                                     PlanarPose(10.0, 5.0, 1.2), PlanarPose(11.0, 4.5, 1.0)};
  auto result = localizer->Localize(guesses, scan);
  REQUIRE(result.ok());
  REQUIRE(result->found);
  CHECK(result->guess_index == 2);  // the first within reach, not the exact last one
  CHECK(result->guesses_tried == 3);
  CHECK(PositionError(result->X_WB, X_WB) < 0.05);
}

TEST_CASE("garbage and empty scans are not found, not errors", "[grid_localizer_2d]") {
  auto localizer = MakeLocalizer();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-8.0, 8.0);
  LidarPoints garbage;
  for (int i = 0; i < 700; ++i) garbage.points_L.emplace_back(coordinate(rng), coordinate(rng), 0.0);
  auto result = localizer->Localize({PlanarPose(5.0, 5.0, 0.0), PlanarPose(10.0, 3.0, 1.0)},
                                    garbage);
  REQUIRE(result.ok());
  CHECK_FALSE(result->found);
  CHECK(result->guesses_tried == 2);
  CHECK(result->score < result->min_score);

  LidarPoints few;
  few.points_L = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  result = localizer->Localize({PlanarPose(5.0, 5.0, 0.0)}, few);
  REQUIRE(result.ok());
  CHECK_FALSE(result->found);
  CHECK_THAT(result->reason, Catch::Contains("2 usable points"));

  Pose bad = PlanarPose(1.0, 1.0, 0.0);
  bad.translation().x() = std::nan("");
  CHECK_FALSE(localizer->Localize({bad}, garbage).ok());
}

TEST_CASE("map survives a map_server PGM + YAML round trip", "[grid_localizer_2d]") {
  const std::filesystem::path dir =
      std::filesystem::path(VIRELOC_BINARY_DIR) / "test_output" / "grid_localizer_2d";
  std::filesystem::create_directories(dir);
  const std::string yaml = (dir / "layout.yaml").string();
  REQUIRE(SaveGridMap(LayoutMap(), yaml).ok());
  auto localizer = GridLocalizer2D::Load(yaml, {});
  INFO(localizer.message());
  REQUIRE(localizer.ok());
  CHECK((*localizer)->map().width_cells() == LayoutMap().width_cells());

  auto lidar = MakeLidar();
  const Pose X_WB = PlanarPose(6.5, 6.0, -0.7);
  const LidarPoints scan = testing::ScanAt(*lidar, testing::TestLidar(0.01, 0.02), X_WB, 21);
  auto result = (*localizer)->Localize({PlanarPose(8.5, 3.5, -0.5)}, scan);
  REQUIRE(result.ok());
  INFO("score " << result->score);
  REQUIRE(result->found);
  CHECK(PositionError(result->X_WB, X_WB) < 0.05);
  CHECK(AngleBetween(result->X_WB, X_WB) < 1.0 * kDeg);

  CHECK_FALSE(GridLocalizer2D::Load((dir / "missing.yaml").string(), {}).ok());
}

TEST_CASE("bad options are rejected with the field name", "[grid_localizer_2d]") {
  GridLocalizerOptions2D options;
  options.min_score = 1.5;
  auto localizer = GridLocalizer2D::Create(LayoutMap(), options);
  REQUIRE_FALSE(localizer.ok());
  CHECK_THAT(localizer.message(), Catch::Contains("min_score = 1.5"));
  CHECK_FALSE(GridLocalizer2D::Create(GridMap(), {}).ok());
}

}  // namespace vireloc::sim
