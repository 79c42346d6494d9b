// The 2D primary-localizer stand-in on the office scene: map from EmbreeLidar scans
// at free poses, then localizations at random free spots with 5 guesses (the right
// one last, 3 m off), one guess, and 5 wrong guesses. Medians, one JSON per line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "renderers/embree/embree_lidar.hpp"
#include "sim/localizer/grid_localizer_2d.hpp"
#include "sim/localizer/ndt_localizer_3d.hpp"
#include "sim/localizer/occupancy_grid_builder_2d.hpp"
#include "sim/rig/lidar_points_from_scan.hpp"
#include "sim/world/world.hpp"
#include "vireloc/units.hpp"

namespace {

using vireloc::LidarPoints;
using vireloc::PlanarPose;
using vireloc::Pose;

using vireloc::kPi;

double ElapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// A seed `distance_m` from the truth in a random direction, its heading off by up to
// +-max_heading_deg / 2: what a guess of the add-on looks like to the localizer.
Pose SeedNear(const Pose& X_WB, double distance_m, double max_heading_deg, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double heading = 2.0 * kPi * unit(rng);
  return PlanarPose(X_WB.translation().x() + distance_m * std::cos(heading),
                    X_WB.translation().y() + distance_m * std::sin(heading),
                    vireloc::YawOf(X_WB) + (unit(rng) - 0.5) * max_heading_deg * kPi / 180.0);
}

double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Office {
  vireloc::sim::World world;
  std::unique_ptr<vireloc::render::EmbreeLidar> lidar;
  vireloc::render::LidarModel model = vireloc::render::LidarModel::Planar(360.0, 0.25, 0.1, 30.0);
  Pose X_BL = Pose::Identity();

  LidarPoints ScanAt(const Pose& X_WB, std::uint64_t seed) const {
    return vireloc::sim::ToLidarPoints(lidar->Scan(model, X_WB * X_BL, seed), X_BL, 0.0);
  }
  Pose RandomFreePose(std::mt19937& rng) const {
    const auto& b = world.bounds();
    std::uniform_real_distribution<double> x(b.min_m.x(), b.max_m.x()), y(b.min_m.y(), b.max_m.y());
    std::uniform_real_distribution<double> yaw(-kPi, kPi);
    for (;;) {
      const double px = x(rng), py = y(rng);
      if (world.IsFree(px, py, 0.35)) return PlanarPose(px, py, yaw(rng));
    }
  }
};

}  // namespace

int main() {
  const std::string path = std::string(VIRELOC_SOURCE_DIR) + "/scenes/office.yaml";
  auto world = vireloc::sim::World::Load(path);
  if (!world.ok()) {
    std::fprintf(stderr, "%s\n", world.message().c_str());
    return 1;
  }
  Office office{*world, nullptr};
  std::string error;
  office.lidar = vireloc::render::EmbreeLidar::Create(office.world.geometry(), {1}, &error);
  if (!office.lidar) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  office.X_BL.translation() = Eigen::Vector3d(0.1, 0.0, 0.3);
  office.model.range_noise_sigma_m = 0.01;

  // Mapping: scans every metre over the free floor.
  auto start = std::chrono::steady_clock::now();
  vireloc::sim::OccupancyGridBuilder2D builder{vireloc::sim::OccupancyGridOptions2D{}};
  const auto& bounds = office.world.bounds();
  std::uint64_t seed = 1000;
  for (double x = bounds.min_m.x() + 0.5; x < bounds.max_m.x(); x += 1.0) {
    for (double y = bounds.min_m.y() + 0.5; y < bounds.max_m.y(); y += 1.0) {
      if (!office.world.IsFree(x, y, 0.35)) continue;
      const Pose X_WB = PlanarPose(x, y, 0.3 * x);
      builder.AddScan(X_WB, office.ScanAt(X_WB, seed++));
    }
  }
  auto map = builder.Build();
  if (!map.ok()) {
    std::fprintf(stderr, "%s\n", map.message().c_str());
    return 1;
  }
  const double build_ms = ElapsedMs(start);
  start = std::chrono::steady_clock::now();
  auto localizer = vireloc::sim::GridLocalizer2D::Create(*map, {});
  const double precompute_ms = ElapsedMs(start);
  if (!localizer.ok()) {
    std::fprintf(stderr, "%s\n", localizer.message().c_str());
    return 1;
  }
  std::fprintf(stderr, "office map: %d scans, %d x %d cells\n", builder.ScanCount(),
               map->width_cells(), map->height_cells());

  std::mt19937 rng(7);
  std::vector<double> five_ms, one_ms, wrong_ms, five_cpu_ms;
  int five_ok = 0, one_ok = 0, wrong_refused = 0;
  const int attempts = std::getenv("VIRELOC_BENCH_QUICK") ? 5 : 20;
  for (int a = 0; a < attempts; ++a) {
    const Pose X_WB = office.RandomFreePose(rng);
    const LidarPoints scan = office.ScanAt(X_WB, 5000 + a);
    const Pose near = SeedNear(X_WB, 3.0, 30.0, rng);
    std::vector<Pose> wrong;
    while (wrong.size() < 5) {
      const Pose candidate = office.RandomFreePose(rng);
      if ((candidate.translation() - X_WB.translation()).norm() > 9.0) wrong.push_back(candidate);
    }
    auto success = [&](const vireloc::Result<vireloc::PrimaryLocalization>& r) {
      return r.ok() && r->found &&
             (r->X_WB.translation() - X_WB.translation()).head<2>().norm() < 0.10 &&
             vireloc::AngleBetween(r->X_WB, X_WB) < 2.0 * kPi / 180.0;
    };
    std::vector<Pose> five(wrong.begin(), wrong.begin() + 4);
    five.push_back(near);
    start = std::chrono::steady_clock::now();
    const double cpu_start = CpuMs();
    auto r5 = (*localizer)->Localize(five, scan);
    five_cpu_ms.push_back(CpuMs() - cpu_start);
    five_ms.push_back(ElapsedMs(start));
    five_ok += success(r5) && r5->guess_index == 4 ? 1 : 0;
    start = std::chrono::steady_clock::now();
    auto r1 = (*localizer)->Localize({near}, scan);
    one_ms.push_back(ElapsedMs(start));
    one_ok += success(r1) ? 1 : 0;
    start = std::chrono::steady_clock::now();
    auto rw = (*localizer)->Localize(wrong, scan);
    wrong_ms.push_back(ElapsedMs(start));
    wrong_refused += rw.ok() && !rw->found ? 1 : 0;
    std::fprintf(stderr, "attempt %d: 5 guesses %s (index %d, score %.3f) %.0f ms; wrong: %s %.3f\n",
                 a, success(r5) ? "ok" : "FAIL", r5.ok() ? r5->guess_index : -1,
                 r5.ok() ? r5->score : 0.0, five_ms.back(),
                 rw.ok() && !rw->found ? "refused" : "ACCEPTED", rw.ok() ? rw->score : 0.0);
  }
  const std::string extra = "\"scene\": \"office\", \"attempts\": " + std::to_string(attempts);
  vireloc::bench::PrintJson("localize2d_5guesses_ms", Median(five_ms),
                            extra + ", \"success_rate\": " +
                                std::to_string(static_cast<double>(five_ok) / attempts) +
                                ", \"cpu_ms\": " + std::to_string(Median(five_cpu_ms)) +
                                ", \"max_ms\": " +
                                std::to_string(*std::max_element(five_ms.begin(), five_ms.end())));
  vireloc::bench::PrintJson("localize2d_1guess_ms", Median(one_ms),
                            extra + ", \"success_rate\": " +
                                std::to_string(static_cast<double>(one_ok) / attempts));
  vireloc::bench::PrintJson("localize2d_5wrong_ms", Median(wrong_ms),
                            extra + ", \"refused_rate\": " +
                                std::to_string(static_cast<double>(wrong_refused) / attempts));
  vireloc::bench::PrintJson("grid2d_build_ms", build_ms,
                            "\"scans\": " + std::to_string(builder.ScanCount()) +
                                ", \"precompute_ms\": " + std::to_string(precompute_ms));

  // 3D: NDT map from 16-beam scans every 2 m; localize from a guess 2 m off.
  Office office3d{office.world, std::move(office.lidar)};
  office3d.model = vireloc::render::LidarModel::MultiBeam(16, -15.0, 15.0, 0.4, 0.1, 60.0);
  office3d.model.range_noise_sigma_m = 0.01;
  office3d.X_BL.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);
  start = std::chrono::steady_clock::now();
  vireloc::sim::NdtMapBuilder3D cloud;
  for (double x = bounds.min_m.x() + 1.0; x < bounds.max_m.x(); x += 2.0) {
    for (double y = bounds.min_m.y() + 1.0; y < bounds.max_m.y(); y += 2.0) {
      if (office3d.world.IsFree(x, y, 0.35)) cloud.AddScan(PlanarPose(x, y, 0.0), office3d.ScanAt(PlanarPose(x, y, 0.0), seed++));
    }
  }
  auto ndt = vireloc::sim::NdtLocalizer3D::Create(cloud.points_W(), {});
  const double ndt_build_ms = ElapsedMs(start);
  if (!ndt.ok()) {
    std::fprintf(stderr, "%s\n", ndt.message().c_str());
    return 1;
  }
  std::vector<double> ndt_ms;
  int ndt_ok = 0, ndt_refused = 0;
  const int ndt_attempts = attempts / 2;
  for (int a = 0; a < ndt_attempts; ++a) {
    const Pose X_WB = office3d.RandomFreePose(rng);
    const LidarPoints scan = office3d.ScanAt(X_WB, 9000 + a);
    const Pose near = SeedNear(X_WB, 2.0, 20.0, rng);
    start = std::chrono::steady_clock::now();
    auto r = (*ndt)->Localize({near}, scan);
    ndt_ms.push_back(ElapsedMs(start));
    ndt_ok += r.ok() && r->found &&
                      (r->X_WB.translation() - X_WB.translation()).norm() < 0.10 &&
                      vireloc::AngleBetween(r->X_WB, X_WB) < 2.0 * kPi / 180.0
                  ? 1
                  : 0;
    Pose far = office3d.RandomFreePose(rng);
    while ((far.translation() - X_WB.translation()).norm() < 9.0) far = office3d.RandomFreePose(rng);
    auto w = (*ndt)->Localize({far}, scan);
    ndt_refused += w.ok() && !w->found ? 1 : 0;
    std::fprintf(stderr, "ndt attempt %d: %s score %.3f %.0f ms; far seed %s %.3f\n", a,
                 r.ok() && r->found ? "found" : "not found", r.ok() ? r->score : 0.0,
                 ndt_ms.back(), w.ok() && !w->found ? "refused" : "ACCEPTED",
                 w.ok() ? w->score : 0.0);
  }
  vireloc::bench::PrintJson("localize3d_ndt_1guess_ms", Median(ndt_ms),
                            "\"scene\": \"office\", \"attempts\": " + std::to_string(ndt_attempts) +
                                ", \"success_rate\": " +
                                std::to_string(static_cast<double>(ndt_ok) / ndt_attempts) +
                                ", \"far_seed_refused_rate\": " +
                                std::to_string(static_cast<double>(ndt_refused) / ndt_attempts) +
                                ", \"map_points\": " + std::to_string(cloud.points_W().size()) +
                                ", \"build_ms\": " + std::to_string(ndt_build_ms));
  return 0;
}
