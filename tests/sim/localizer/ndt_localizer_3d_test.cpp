// The 3D NDT stand-in on a map made from its own 16-beam EmbreeLidar scans of the
// asymmetric test room (with a floor): converges from seeds metres off and refuses
// a seed on the wrong side.
#include "sim/localizer/ndt_localizer_3d.hpp"

#include <catch2/catch.hpp>

#include "sim/localizer/global_search_3d.hpp"
#include "sim/localizer/test_layout_2d.hpp"

namespace vireloc::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

render::SceneGeometry RoomWithFloor() {
  render::SceneGeometry geometry = testing::LayoutGeometry();
  render::Mesh floor = testing::BoxMesh({{-0.2, -0.2}, {14.2, 10.2}}, 0.1, 99);
  for (Eigen::Vector3f& p : floor.positions_W) p.z() -= 0.1f;
  geometry.meshes.push_back(floor);
  return geometry;
}

render::LidarModel Lidar3D() {
  render::LidarModel model = render::LidarModel::MultiBeam(16, -15.0, 15.0, 1.0, 0.1, 60.0);
  model.range_noise_sigma_m = 0.01;
  return model;
}

struct Fixture {
  std::unique_ptr<render::EmbreeLidar> lidar;
  std::unique_ptr<NdtLocalizer3D> localizer;
  std::vector<Eigen::Vector3d> map_points_W;
};

const Fixture& Shared() {
  static const Fixture fixture = [] {
    Fixture f;
    std::string error;
    f.lidar = render::EmbreeLidar::Create(RoomWithFloor(), {}, &error);
    NdtMapBuilder3D builder;
    std::uint64_t seed = 1;
    for (double x = 0.75; x < 14.0; x += 1.5) {
      for (double y = 0.75; y < 10.0; y += 1.5) {
        if (!testing::IsFree({x, y}, 0.4)) continue;
        const Pose X_WB = PlanarPose(x, y, 0.2 * y);
        builder.AddScan(X_WB, testing::ScanAt(*f.lidar, Lidar3D(), X_WB, seed++));
      }
    }
    f.map_points_W = builder.points_W();
    auto localizer = NdtLocalizer3D::Create(builder.points_W(), {});
    if (localizer.ok()) f.localizer = std::move(localizer.value());
    return f;
  }();
  return fixture;
}

}  // namespace

TEST_CASE("NDT converges from seeds 1.5-2 m and 10 deg off", "[ndt_localizer_3d]") {
  const Fixture& f = Shared();
  REQUIRE(f.lidar != nullptr);
  REQUIRE(f.localizer != nullptr);
  const std::vector<Pose> truths = {PlanarPose(2.5, 4.5, 0.3), PlanarPose(11.5, 4.0, -1.2),
                                    PlanarPose(7.0, 8.2, 2.5)};
  const std::vector<Eigen::Vector3d> offsets = {
      {1.5, -1.0, 10.0 * kDeg}, {-1.0, 1.2, -8.0 * kDeg}, {1.2, -1.0, 10.0 * kDeg}};
  for (std::size_t i = 0; i < truths.size(); ++i) {
    const Pose& X_WB = truths[i];
    const Pose guess = PlanarPose(X_WB.translation().x() + offsets[i].x(),
                                  X_WB.translation().y() + offsets[i].y(),
                                  YawOf(X_WB) + offsets[i].z());
    auto result = f.localizer->Localize({guess}, testing::ScanAt(*f.lidar, Lidar3D(), X_WB, 50 + i));
    REQUIRE(result.ok());
    INFO("pose " << i << ": " << result->reason << " score " << result->score);
    REQUIRE(result->found);
    CHECK(result->score >= result->min_score);
    CHECK((result->X_WB.translation() - X_WB.translation()).norm() < 0.05);
    CHECK(AngleBetween(result->X_WB, X_WB) < 1.0 * kDeg);
  }
}

TEST_CASE("NDT refuses a seed on the wrong side of the room", "[ndt_localizer_3d]") {
  const Fixture& f = Shared();
  REQUIRE(f.localizer != nullptr);
  const Pose X_WB = PlanarPose(2.5, 5.0, 0.2);
  auto result = f.localizer->Localize({PlanarPose(11.5, 5.0, 0.2)},
                                      testing::ScanAt(*f.lidar, Lidar3D(), X_WB, 77));
  REQUIRE(result.ok());
  INFO(result->reason);
  CHECK_FALSE(result->found);
  CHECK(result->score < result->min_score);
}

}  // namespace vireloc::sim

namespace vireloc::sim {

TEST_CASE("the 3D global search finds the pose from no guess at any heading",
          "[ndt_localizer_3d][global]") {
  const Fixture& f = Shared();
  REQUIRE(f.lidar);
  auto global = GlobalSearch3D::Create(f.map_points_W, {});
  REQUIRE(global.ok());
  // Seeds only where the map has ground: inside the 14 x 10 m room, 12 headings each.
  const std::vector<Pose>& seeds = (*global)->seeds_X_WB();
  REQUIRE(seeds.size() >= 12);
  CHECK(seeds.size() % 12 == 0);
  for (const Pose& seed : seeds) {
    CHECK(seed.translation().x() > -1.0);
    CHECK(seed.translation().x() < 15.0);
    CHECK(std::abs(seed.translation().z()) < 0.3);
  }
  // Off the lattice in position and heading, far from the map origin.
  int found = 0;
  const Pose cases[] = {PlanarPose(2.3, 7.9, 2.6), PlanarPose(11.6, 2.2, -1.3),
                        PlanarPose(6.1, 4.7, 0.4)};
  for (std::size_t i = 0; i < 3; ++i) {
    auto result = (*global)->Localize(testing::ScanAt(*f.lidar, Lidar3D(), cases[i], 90 + i));
    REQUIRE(result.ok());
    INFO("case " << i << " score " << result->score << " reason " << result->reason);
    if (!result->found) continue;
    ++found;
    CHECK(result->guess_index == -1);
    CHECK((result->X_WB.translation() - cases[i].translation()).head<2>().norm() < 0.2);
  }
  CHECK(found == 3);
}

TEST_CASE("the 3D global search refuses an empty map and bad options",
          "[ndt_localizer_3d][global]") {
  CHECK_FALSE(GlobalSearch3D::Create({}, {}).ok());
  GlobalSearchOptions3D bad;
  bad.refine_count = 0;
  const Fixture& f = Shared();
  auto result = GlobalSearch3D::Create(f.map_points_W, {}, bad);
  REQUIRE_FALSE(result.ok());
  CHECK_THAT(result.message(), Catch::Contains("refine_count"));
}

}  // namespace vireloc::sim
