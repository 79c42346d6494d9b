// The 3D NDT stand-in on the real park scene with the outdoor rig's 32-beam LiDAR:
// the map is the voxel cloud of scans along the main road, saved as lidar_map.pcd
// and loaded back, as the scenario runner does. Like the real thing it converges
// from a seed a few metres off and refuses a seed on the wrong side of the map. Also:
// the PCD file's checks (corruption, truncation, version) name the file.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scratch_files.hpp"
#include "sim/localizer/ndt_localizer_3d.hpp"
#include "sim/localizer/ndt_point_cloud_3d.hpp"
#include "sim/rig/lidar_points_from_scan.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/rig/sensor_rig.hpp"
#include "sim/scenario/report/cloud_top_view.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
using testing::kSource;
using testing::ReadText;

fs::path ScratchDir() {
  const fs::path dir = fs::temp_directory_path() / ("vireloc_ndt_park_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

struct ParkFixture {
  std::optional<SensorRig> rig;  // LiDAR only (cameras dropped: no GL context needed)
  std::vector<Eigen::Vector3d> cloud_W;
  std::unique_ptr<NdtLocalizer3D> localizer;
  std::string pcd_path;
  std::string error;

  LidarPoints ScanAt(const Pose& X_WB, std::uint64_t frame) const {
    auto scan = rig->ScanLidar(0, X_WB, 3, frame);
    return scan.ok() ? ToLidarPoints(scan->scan, rig->config().lidars[0].X_BL, 0.0) : LidarPoints{};
  }
};

const ParkFixture& Park() {
  static const ParkFixture fixture = [] {
    ParkFixture f;
    auto world = World::Load(kSource + "/scenes/park.yaml");
    auto config = LoadRigConfig(kSource + "/scenarios/rigs/outdoor.yaml");
    if (!world.ok() || !config.ok()) {
      f.error = world.ok() ? config.message() : world.message();
      return f;
    }
    config->cameras.clear();
    auto rig = SensorRig::Create(*config, world->geometry());
    if (!rig.ok()) {
      f.error = rig.message();
      return f;
    }
    f.rig.emplace(std::move(*rig));
    // Mapping: the main road eastwards, one scan every 4 m.
    VoxelCloudBuilder3D builder(0.25, 60.0);
    std::uint64_t frame = 0;
    for (double x_m = -48.0; x_m <= 48.0; x_m += 4.0) {
      const Pose X_WB = PlanarPose(x_m, -1.5, 0.0);
      builder.AddScan(X_WB, f.ScanAt(X_WB, frame++));
    }
    f.pcd_path = (ScratchDir() / "lidar_map.pcd").string();
    const Status saved = SavePointCloudPcd(f.pcd_path, builder.Points());
    auto loaded = LoadPointCloudPcd(f.pcd_path);
    if (!saved.ok() || !loaded.ok()) {
      f.error = saved.ok() ? loaded.message() : saved.message();
      return f;
    }
    f.cloud_W = std::move(*loaded);
    // The pyramid scenarios/park_*.yaml use: outdoors, a coarse 6 m level widens the
    // basin for seeds metres and ~10 deg off; 0.75 m at the end for the fine fit.
    NdtLocalizerOptions3D options;
    options.voxel_sizes_m = {6.0, 3.0, 1.5, 0.75};
    auto localizer = NdtLocalizer3D::Create(f.cloud_W, options);
    if (!localizer.ok()) {
      f.error = localizer.message();
      return f;
    }
    f.localizer = std::move(*localizer);
    return f;
  }();
  return fixture;
}

}  // namespace

TEST_CASE("park NDT: converges from seeds about 3 m and 10 deg off", "[ndt_park]") {
  const ParkFixture& f = Park();
  INFO(f.error);
  REQUIRE(f.localizer != nullptr);
  // The robot is 2.5 m left of the mapping lane, the seed is off along and across it.
  const std::vector<Pose> truths = {PlanarPose(-30.0, 1.0, 0.1), PlanarPose(5.0, 1.0, -0.15),
                                    PlanarPose(30.0, 1.0, 3.0)};
  const std::vector<Eigen::Vector3d> offsets = {
      {2.0, -2.0, 10.0 * kDeg}, {-2.0, 2.0, -10.0 * kDeg}, {-1.5, -2.5, 8.0 * kDeg}};
  for (std::size_t i = 0; i < truths.size(); ++i) {
    const Pose& X_WB = truths[i];
    const Pose guess = PlanarPose(X_WB.translation().x() + offsets[i].x(), X_WB.translation().y() + offsets[i].y(),
                                  YawOf(X_WB) + offsets[i].z());
    auto result = f.localizer->Localize({guess}, f.ScanAt(X_WB, 100 + i));
    REQUIRE(result.ok());
    INFO("pose " << i << ": " << result->reason << " score " << result->score);
    REQUIRE(result->found);
    CHECK(result->guess_index == 0);
    CHECK(result->score >= result->min_score);
    CHECK((result->X_WB.translation() - X_WB.translation()).norm() < 0.10);
    CHECK(AngleBetween(result->X_WB, X_WB) < 1.0 * kDeg);
  }
}

TEST_CASE("park NDT: refuses a seed on the wrong side of the map, accepts the next good one", "[ndt_park]") {
  const ParkFixture& f = Park();
  INFO(f.error);
  REQUIRE(f.localizer != nullptr);
  const Pose X_WB = PlanarPose(-30.0, 1.0, 0.0);
  const LidarPoints scan = f.ScanAt(X_WB, 200);
  auto wrong = f.localizer->Localize({PlanarPose(30.0, 1.0, 0.0)}, scan);
  REQUIRE(wrong.ok());
  INFO(wrong->reason);
  CHECK_FALSE(wrong->found);
  CHECK(wrong->score < wrong->min_score);
  CHECK(wrong->guesses_tried == 1);
  // Ranked guesses: the wrong one first, then one 2 m off: the second wins.
  auto ranked = f.localizer->Localize({PlanarPose(30.0, 1.0, 0.0), PlanarPose(-28.0, 1.5, 0.05)}, scan);
  REQUIRE(ranked.ok());
  REQUIRE(ranked->found);
  CHECK(ranked->guess_index == 1);
  CHECK((ranked->X_WB.translation() - X_WB.translation()).norm() < 0.10);
}

TEST_CASE("park NDT: a scan that is mostly lawn does not verify a seed far away", "[ndt_park]") {
  const ParkFixture& f = Park();
  REQUIRE(f.localizer != nullptr);
  // South of the depot, 50 m from the mapped road: nearly every return is grass, which
  // matches the road's ground anywhere. The seeds a robot without the add-on would try
  // (the map origin, the end of the mapping run) must not be accepted.
  const LidarPoints scan = f.ScanAt(PlanarPose(-50.0, -50.0, -1.6), 300);
  auto result = f.localizer->Localize({PlanarPose(0.0, 0.0, 0.0), PlanarPose(48.0, -1.5, 0.0)}, scan);
  REQUIRE(result.ok());
  INFO(result->reason << " score " << result->score);
  CHECK_FALSE(result->found);
  CHECK(result->score < result->min_score);
}

TEST_CASE("park NDT: the cloud's top view marks walls and cars, not the lawn", "[ndt_park]") {
  const ParkFixture& f = Park();
  REQUIRE_FALSE(f.cloud_W.empty());
  const GridMap view = CloudTopView(f.cloud_W);
  REQUIRE(view.width_cells() > 0);
  const auto count = [&](Eigen::Vector2d low_W, Eigen::Vector2d high_W, std::int8_t value) {
    int n = 0;
    for (double x = low_W.x(); x <= high_W.x(); x += 0.25) {
      for (double y = low_W.y(); y <= high_W.y(); y += 0.25) {
        const auto cell = view.WorldToCell({x, y});
        n += cell && view.value(*cell) == value ? 1 : 0;
      }
    }
    return n;
  };
  // warehouse_b spans y -47.5..-22.5 at x -10..30: its north wall faces the road.
  CHECK(count({8.0, -23.0}, {12.0, -22.0}, GridMap::kOccupied) >= 10);
  // The road itself is floor only.
  CHECK(count({8.0, 0.5}, {12.0, 2.5}, GridMap::kOccupied) == 0);
  CHECK(count({8.0, 0.5}, {12.0, 2.5}, GridMap::kFree) >= 20);
}

TEST_CASE("lidar_map.pcd: corrupted, truncated or other-version files are errors naming the file", "[ndt_park][pcd]") {
  const ParkFixture& f = Park();
  REQUIRE_FALSE(f.pcd_path.empty());
  const std::string bytes = ReadText(f.pcd_path);
  REQUIRE(bytes.size() > 1000);
  CHECK(bytes.find("VERSION 0.7\nFIELDS x y z\n") != std::string::npos);
  const fs::path dir = ScratchDir();
  const auto write = [&](const std::string& name, const std::string& content) {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    return path;
  };
  std::string flipped = bytes;
  flipped[bytes.size() - 100] ^= 0x5a;
  const std::string other_version = [&] {
    std::string text = bytes;
    const auto at = text.find("lidar_map version 1");
    REQUIRE(at != std::string::npos);
    text[at + std::string("lidar_map version ").size()] = '7';
    return text;
  }();
  struct Case {
    std::string name, content, expect;
  };
  const std::vector<Case> cases = {
      {"flipped.pcd", flipped, "checksum mismatch"},
      {"truncated.pcd", bytes.substr(0, bytes.size() / 2), "(truncated)"},
      {"version.pcd", other_version, "version 7"},
      {"header_only.pcd", bytes.substr(0, 40), "no `DATA` line"},
  };
  for (const Case& c : cases) {
    const std::string path = write(c.name, c.content);
    auto loaded = LoadPointCloudPcd(path);
    INFO(c.name);
    REQUIRE_FALSE(loaded.ok());
    CHECK_THAT(loaded.message(), Catch::Contains(path));
    CHECK_THAT(loaded.message(), Catch::Contains(c.expect));
  }
  CHECK_FALSE(LoadPointCloudPcd((dir / "missing.pcd").string()).ok());
  CHECK_FALSE(SavePointCloudPcd((dir / "empty.pcd").string(), {}).ok());
}

}  // namespace vireloc::sim
