// The 3D NDT stand-in on a map made from its own 16-beam EmbreeLidar scans of the
// asymmetric test room (with a floor): converges from seeds metres off and refuses
// a seed on the wrong side.
#include <catch2/catch.hpp>

#include "sim/localizer/ndt_localizer_3d.hpp"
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
