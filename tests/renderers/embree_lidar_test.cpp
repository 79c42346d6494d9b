// EmbreeLidar against an analytic box room: every range, hit id and point is
// compared with the ray/box intersection computed here in double precision.
#include "renderers/embree/embree_lidar.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "vireloc/units.hpp"

namespace vireloc::render {
namespace {

// Room [lo, hi]; faces are meshes with ids: 1 = x-, 2 = x+, 3 = y-, 4 = y+, 5 = floor, 6 = ceiling.
const Eigen::Vector3d kRoomLo(-3.0, -2.0, 0.0);
const Eigen::Vector3d kRoomHi(5.0, 4.0, 3.0);

// One axis-aligned rectangle as two triangles at coordinate `value` on `axis`.
Mesh FaceMesh(int axis, double value, std::uint32_t id) {
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  Mesh mesh;
  for (int corner = 0; corner < 4; ++corner) {
    Eigen::Vector3d p;
    p[axis] = value;
    p[u] = (corner == 1 || corner == 2) ? kRoomHi[u] : kRoomLo[u];
    p[v] = (corner >= 2) ? kRoomHi[v] : kRoomLo[v];
    mesh.positions_W.push_back(p.cast<float>());
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.instance_id = id;
  return mesh;
}

SceneGeometry BoxRoom() {
  SceneGeometry geometry;
  geometry.materials.emplace_back();
  for (int axis = 0; axis < 3; ++axis) {
    geometry.meshes.push_back(FaceMesh(axis, kRoomLo[axis], static_cast<std::uint32_t>(2 * axis + 1)));
    geometry.meshes.push_back(FaceMesh(axis, kRoomHi[axis], static_cast<std::uint32_t>(2 * axis + 2)));
  }
  return geometry;
}

struct Expected {
  double range_m;
  std::uint32_t id;
  double margin_m;  // distance to the next-nearest face along the ray (edge proximity)
};

// Where a ray from inside the room leaves it.
Expected ExitOfRoom(const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W) {
  double best = std::numeric_limits<double>::infinity();
  double second = best;
  std::uint32_t id = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d_W[axis]) < 1e-12) continue;
    const bool positive = d_W[axis] > 0.0;
    const double bound = positive ? kRoomHi[axis] : kRoomLo[axis];
    const double t = (bound - p_W[axis]) / d_W[axis];
    if (t < best) {
      second = best;
      best = t;
      id = static_cast<std::uint32_t>(2 * axis + (positive ? 2 : 1));
    } else if (t < second) {
      second = t;
    }
  }
  return {best, id, second - best};
}

std::unique_ptr<EmbreeLidar> MakeLidar(int threads = 1) {
  std::string error;
  auto lidar = EmbreeLidar::Create(BoxRoom(), EmbreeLidarOptions{threads}, &error);
  INFO(error);
  REQUIRE(lidar != nullptr);
  return lidar;
}

Eigen::Isometry3d SensorPose(double roll_rad, double pitch_rad, double yaw_rad) {
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  X_WL.translation() = Eigen::Vector3d(0.7, 0.4, 1.3);
  X_WL.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return X_WL;
}

// Compares every ray of a noise-free scan with the analytic room.
void CheckAgainstRoom(const LidarModel& model, const Eigen::Isometry3d& X_WL,
                      const LidarScan& scan) {
  REQUIRE(scan.RayCount() == model.RayCount());
  int checked_ids = 0;
  int returns = 0;
  for (int i = 0; i < scan.RayCount(); ++i) {
    const Eigen::Vector3d d_L = model.RayDirection_L(i);
    const Expected expected = ExitOfRoom(X_WL.translation(), X_WL.linear() * d_L);
    const bool in_range = expected.range_m <= model.max_range_m;
    INFO("ray " << i << " expected " << expected.range_m << " got " << scan.ranges_m[i]);
    REQUIRE(scan.HasReturn(i) == in_range);
    if (!in_range) {
      CHECK(scan.instance_ids[i] == kNoInstance);
      continue;
    }
    ++returns;
    REQUIRE(std::abs(scan.ranges_m[i] - expected.range_m) < 1e-4);
    const Eigen::Vector3d p_L = scan.points_L[i].cast<double>();
    REQUIRE((p_L - d_L * expected.range_m).norm() < 1e-4);
    if (expected.margin_m > 1e-3) {
      REQUIRE(scan.instance_ids[i] == expected.id);
      ++checked_ids;
    }
  }
  CHECK(checked_ids > returns / 2);
}

}  // namespace

TEST_CASE("2D scan ranges, points and ids match the analytic box room", "[embree_lidar]") {
  auto lidar = MakeLidar();
  CHECK(lidar->TriangleCount() == 12);
  const LidarModel model = LidarModel::Planar(360.0, 0.25, 0.1, 30.0);
  REQUIRE(model.RayCount() == 1440);
  const Eigen::Isometry3d X_WL = SensorPose(0.0, 0.0, 0.4);
  const LidarScan scan = lidar->Scan(model, X_WL, 1);
  CheckAgainstRoom(model, X_WL, scan);
  CHECK(scan.ReturnCount() == 1440);
  // A planar scan at 1.3 m never sees floor or ceiling.
  for (std::uint32_t id : scan.instance_ids) CHECK((id >= 1 && id <= 4));
}

TEST_CASE("3D multi-beam scan from a tilted sensor matches the room", "[embree_lidar]") {
  auto lidar = MakeLidar();
  const LidarModel model = LidarModel::MultiBeam(16, -15.0, 15.0, 0.5, 0.1, 30.0);
  REQUIRE(model.RayCount() == 16 * 720);
  const Eigen::Isometry3d X_WL = SensorPose(0.2, -0.3, 1.1);
  const LidarScan scan = lidar->Scan(model, X_WL, 1);
  CheckAgainstRoom(model, X_WL, scan);
  int floor_hits = 0;
  int ceiling_hits = 0;
  for (std::uint32_t id : scan.instance_ids) {
    floor_hits += id == 5 ? 1 : 0;
    ceiling_hits += id == 6 ? 1 : 0;
  }
  // Tilted by 0.3 rad in pitch, some beams reach both the floor and the ceiling.
  CHECK(floor_hits > 100);
  CHECK(ceiling_hits > 100);
}

TEST_CASE("max range and min range cut returns", "[embree_lidar]") {
  auto lidar = MakeLidar();
  LidarModel model = LidarModel::Planar(360.0, 0.5, 0.1, 3.0);
  const Eigen::Isometry3d X_WL = SensorPose(0.0, 0.0, 0.0);
  const LidarScan scan = lidar->Scan(model, X_WL, 1);
  CheckAgainstRoom(model, X_WL, scan);  // also asserts "no return" beyond 3 m
  CHECK(scan.ReturnCount() > 0);
  CHECK(scan.ReturnCount() < scan.RayCount());
  for (int i = 0; i < scan.RayCount(); ++i) {
    if (scan.HasReturn(i)) CHECK(scan.ranges_m[i] <= 3.0f);
  }
  model.min_range_m = 2.6;
  const LidarScan near_cut = lidar->Scan(model, X_WL, 1);
  for (int i = 0; i < near_cut.RayCount(); ++i) {
    if (near_cut.HasReturn(i)) CHECK(near_cut.ranges_m[i] >= 2.6f);
  }
  CHECK(near_cut.ReturnCount() < scan.ReturnCount());
}

TEST_CASE("noise is seeded: same seed same scan, other seed differs", "[embree_lidar]") {
  auto lidar = MakeLidar();
  auto lidar_two_threads = MakeLidar(2);
  LidarModel model = LidarModel::MultiBeam(32, -20.0, 20.0, 0.2, 0.1, 30.0);
  model.range_noise_sigma_m = 0.02;
  model.dropout_probability = 0.05;
  const Eigen::Isometry3d X_WL = SensorPose(0.0, 0.0, 0.3);
  const LidarScan a = lidar->Scan(model, X_WL, 42);
  const LidarScan b = lidar->Scan(model, X_WL, 42);
  const LidarScan threaded = lidar_two_threads->Scan(model, X_WL, 42);
  const LidarScan c = lidar->Scan(model, X_WL, 43);
  LidarScan reused = c;  // ScanInto must overwrite every entry of a used buffer
  REQUIRE(lidar->ScanInto(model, X_WL, 42, &reused));
  int differing = 0;
  double sum_sq = 0.0;
  int returns = 0;
  for (int i = 0; i < a.RayCount(); ++i) {
    const bool same_nan = std::isnan(a.ranges_m[i]) && std::isnan(b.ranges_m[i]);
    REQUIRE((same_nan || a.ranges_m[i] == b.ranges_m[i]));
    REQUIRE((same_nan || a.ranges_m[i] == threaded.ranges_m[i]));
    REQUIRE(a.instance_ids[i] == threaded.instance_ids[i]);
    REQUIRE((same_nan || a.ranges_m[i] == reused.ranges_m[i]));
    REQUIRE(std::isnan(a.ranges_m[i]) == std::isnan(reused.ranges_m[i]));
    const bool c_nan = std::isnan(c.ranges_m[i]);
    if (std::isnan(a.ranges_m[i]) != c_nan || (!c_nan && a.ranges_m[i] != c.ranges_m[i])) {
      ++differing;
    }
    if (a.HasReturn(i)) {
      const double truth =
          ExitOfRoom(X_WL.translation(), X_WL.linear() * model.RayDirection_L(i)).range_m;
      sum_sq += (a.ranges_m[i] - truth) * (a.ranges_m[i] - truth);
      ++returns;
    }
  }
  CHECK(differing > a.RayCount() / 2);
  const double sigma_m = std::sqrt(sum_sq / returns);
  CHECK(sigma_m == Approx(0.02).epsilon(0.05));
}

TEST_CASE("dropout rate is close to the configured probability", "[embree_lidar]") {
  auto lidar = MakeLidar();
  LidarModel model = LidarModel::MultiBeam(32, -20.0, 20.0, 0.2, 0.1, 30.0);
  model.dropout_probability = 0.3;
  const LidarScan scan = lidar->Scan(model, SensorPose(0.0, 0.0, 0.0), 7);
  // Every ray hits a wall in a closed room, so only dropout removes returns.
  const double kept = static_cast<double>(scan.ReturnCount()) / scan.RayCount();
  CHECK(kept == Approx(0.7).margin(0.01));
  for (int i = 0; i < scan.RayCount(); ++i) {
    if (!scan.HasReturn(i)) CHECK(scan.instance_ids[i] == kNoInstance);
  }
}

TEST_CASE("bad geometry and bad models are errors, not crashes", "[embree_lidar]") {
  std::string error;
  CHECK(EmbreeLidar::Create(SceneGeometry{}, {}, &error) == nullptr);
  CHECK_THAT(error, Catch::Contains("no triangles"));

  SceneGeometry broken = BoxRoom();
  broken.meshes[2].indices[4] = 99;
  CHECK(EmbreeLidar::Create(broken, {}, &error) == nullptr);
  CHECK_THAT(error, Catch::Contains("meshes[2].indices"));

  auto lidar = MakeLidar();
  LidarModel model = LidarModel::Planar(360.0, 1.0, 0.1, 30.0);
  model.max_range_m = -1.0;
  const LidarScan scan = lidar->Scan(model, Eigen::Isometry3d::Identity(), 1, &error);
  CHECK(scan.RayCount() == 0);
  CHECK_THAT(error, Catch::Contains("max_range_m"));
  model = LidarModel::Planar(360.0, 1.0, 0.1, 30.0);
  model.dropout_probability = 1.5;
  CHECK_THAT(model.Validate(), Catch::Contains("dropout_probability = 1.5"));
}

TEST_CASE("planar model geometry: fan edges and full circle", "[embree_lidar]") {
  const LidarModel fan = LidarModel::Planar(270.0, 0.5, 0.1, 20.0);
  CHECK(fan.RayCount() == 541);
  CHECK(fan.RayDirection_L(0).y() == Approx(-std::sin(0.75 * kPi)).margin(1e-12));
  CHECK(fan.RayDirection_L(270).x() == Approx(1.0).margin(1e-12));
  const LidarModel circle = LidarModel::Planar(360.0, 0.25, 0.1, 30.0);
  // +90 deg azimuth looks along +y (left).
  CHECK(circle.RayDirection_L(720 + 360).y() == Approx(1.0).margin(1e-12));
}

}  // namespace vireloc::render
