// NDT stand-in on the park (outdoor rig, 32-beam LiDAR): convergence basin and time
// per registration as a function of the seed's distance, for the default pyramid
// (4/2/1 m, the baseline) and the park scenarios' pyramid (6/3/1.5/0.75 m), in the
// same run. Map: scans every 2 m along the main road at noisy primary-SLAM poses
// (the scenarios' default noise), voxel centroids 0.25 m. Relocalization poses are
// 2.4 m left of the mapping lane. One JSON line per (pyramid, seed distance), plus
// the wrong-side refusal rate.
#include <cmath>
#include <cstdio>
#include <random>

#include "bench_util.hpp"
#include "sim/localizer/ndt_localizer_3d.hpp"
#include "sim/localizer/ndt_point_cloud_3d.hpp"
#include "sim/rig/lidar_points_from_scan.hpp"
#include "sim/rig/primary_slam_pose.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/rig/sensor_rig.hpp"
#include "sim/world/world.hpp"

namespace {

using namespace vireloc;
using namespace vireloc::sim;
using Clock = std::chrono::steady_clock;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

LidarPoints ScanAt(const SensorRig& rig, const Pose& X_WB, std::uint64_t frame) {
  auto scan = rig.ScanLidar(0, X_WB, 11, frame);
  return scan.ok() ? ToLidarPoints(scan->scan, rig.config().lidars[0].X_BL, 0.0) : LidarPoints{};
}

std::string Pyramid(const std::vector<double>& sizes) {
  std::string text;
  for (double size : sizes) text += (text.empty() ? "" : "/") + std::to_string(size).substr(0, 4);
  return text;
}

}  // namespace

int main() {
  const std::string source = VIRELOC_SOURCE_DIR;
  auto world = World::Load(source + "/scenes/park.yaml");
  auto config = LoadRigConfig(source + "/scenarios/rigs/outdoor.yaml");
  if (!world.ok() || !config.ok()) {
    std::fprintf(stderr, "%s\n", world.ok() ? config.message().c_str() : world.message().c_str());
    return 1;
  }
  config->cameras.clear();
  auto rig = SensorRig::Create(*config, world->geometry());
  if (!rig.ok()) {
    std::fprintf(stderr, "%s\n", rig.message().c_str());
    return 1;
  }
  std::fprintf(stderr, "mapping the main road...\n");
  auto start = Clock::now();
  VoxelCloudBuilder3D builder(0.25, 60.0);
  PrimarySlamNoise noise;
  noise.yaw_sigma_deg = 0.3;
  std::uint64_t frame = 0;
  for (double x_m = -50.0; x_m <= 50.0; x_m += 2.0) {
    const Pose X_WB = PlanarPose(x_m, -1.5, 0.0);
    builder.AddScan(NoisySlamPose(X_WB, noise, 11, frame), ScanAt(*rig, X_WB, frame));
    ++frame;
  }
  const std::vector<Eigen::Vector3d> cloud_W = builder.Points();
  bench::PrintJson("ndt_park_map_ms", MsSince(start), "\"points\": " + std::to_string(cloud_W.size()) +
                                                          ", \"scans\": " + std::to_string(frame));

  std::vector<Pose> truths;
  for (int i = 0; i < 6; ++i) truths.push_back(PlanarPose(-40.0 + 16.0 * i, 0.9, i % 2 == 0 ? 0.05 : 3.1));
  std::vector<LidarPoints> scans;
  for (std::size_t i = 0; i < truths.size(); ++i) scans.push_back(ScanAt(*rig, truths[i], 1000 + i));

  for (const std::vector<double>& sizes : {std::vector<double>{4.0, 2.0, 1.0}, std::vector<double>{6.0, 3.0, 1.5, 0.75}}) {
    NdtLocalizerOptions3D options;
    options.voxel_sizes_m = sizes;
    start = Clock::now();
    auto localizer = NdtLocalizer3D::Create(cloud_W, options);
    if (!localizer.ok()) {
      std::fprintf(stderr, "%s\n", localizer.message().c_str());
      return 1;
    }
    const std::string pyramid = "\"pyramid_m\": \"" + Pyramid(sizes) + "\"";
    bench::PrintJson("ndt_park_build_ms", MsSince(start), pyramid);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), yaw_error(-10.0 * kDeg, 10.0 * kDeg);
    for (double distance_m : {1.0, 2.0, 3.0, 4.0, 6.0}) {
      std::fprintf(stderr, "pyramid %s, seeds %.0f m off\n", Pyramid(sizes).c_str(), distance_m);
      int converged = 0, wrong = 0;
      double worst_wrong_m = 0.0;  // position error of the worst wrongly accepted pose
      std::vector<double> samples;
      for (std::size_t i = 0; i < truths.size(); ++i) {
        const double direction = angle(random);
        const Pose seed = PlanarPose(truths[i].translation().x() + distance_m * std::cos(direction),
                                     truths[i].translation().y() + distance_m * std::sin(direction),
                                     YawOf(truths[i]) + yaw_error(random));
        const auto t0 = Clock::now();
        auto result = (*localizer)->Localize({seed}, scans[i]);
        samples.push_back(MsSince(t0));
        if (!result.ok() || !result->found) continue;
        const bool close = (result->X_WB.translation() - truths[i].translation()).norm() <= 0.10 &&
                           AngleBetween(result->X_WB, truths[i]) <= 2.0 * kDeg;
        (close ? converged : wrong) += 1;
        if (!close) {
          worst_wrong_m = std::max(worst_wrong_m, (result->X_WB.translation() - truths[i].translation()).norm());
        }
      }
      std::sort(samples.begin(), samples.end());
      const double n = static_cast<double>(truths.size());
      bench::PrintJson("ndt_park_registration_ms", samples[samples.size() / 2],
                       pyramid + ", \"seed_distance_m\": " + std::to_string(distance_m) +
                           ", \"converged_share\": " + std::to_string(converged / n) +
                           ", \"wrong_accept_share\": " + std::to_string(wrong / n) +
                           ", \"wrong_accept_max_error_m\": " + std::to_string(worst_wrong_m));
    }
    // The wrong side: seeded at the mirror image along the road (x -> -x).
    int refused = 0;
    for (std::size_t i = 0; i < truths.size(); ++i) {
      const Pose seed = PlanarPose(-truths[i].translation().x() + (i < 3 ? 8.0 : -8.0), truths[i].translation().y(),
                                   YawOf(truths[i]));
      auto result = (*localizer)->Localize({seed}, scans[i]);
      refused += result.ok() && !result->found ? 1 : 0;
    }
    bench::PrintJson("ndt_park_wrong_side_refused_share", refused / static_cast<double>(truths.size()), pyramid);
  }
  return 0;
}
