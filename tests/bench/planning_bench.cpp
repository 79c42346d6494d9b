// Coverage planning on a large map: a 100 x 100 m garage-like map at 0.05 m (2000 x 2000
// cells) with a seeded layout of pillars, parking-row walls and irregular obstacles.
// Prints coverage_plan_ms (planner construction + coverage plan, median of 3) with the
// path's coverage, length and turns on the same line; the inflation layer alone (the
// distance transform every plan needs) is measured in the same run as the floor.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>

#include "bench_util.hpp"
#include "vireloc/mapping_planner.hpp"

namespace {

using vireloc::GridCell;
using vireloc::GridMap;

void Box(GridMap* map, double x0, double y0, double x1, double y1) {
  const double r = map->resolution_m();
  for (int row = std::max(0, int(y0 / r)); row < std::min(map->height_cells(), int(y1 / r)); ++row) {
    for (int col = std::max(0, int(x0 / r)); col < std::min(map->width_cells(), int(x1 / r)); ++col) {
      map->set_value(GridCell{col, row}, GridMap::kOccupied);
    }
  }
}

void Disc(GridMap* map, double cx, double cy, double radius) {
  const double r = map->resolution_m();
  for (int row = std::max(0, int((cy - radius) / r)); row < std::min(map->height_cells(), int((cy + radius) / r) + 1); ++row) {
    for (int col = std::max(0, int((cx - radius) / r)); col < std::min(map->width_cells(), int((cx + radius) / r) + 1); ++col) {
      const double x = (col + 0.5) * r - cx, y = (row + 0.5) * r - cy;
      if (x * x + y * y <= radius * radius) map->set_value(GridCell{col, row}, GridMap::kOccupied);
    }
  }
}

GridMap GarageMap(std::uint32_t seed) {
  GridMap map(2000, 2000, 0.05, 0.0, 0.0, 0.0, GridMap::kFree);
  Box(&map, 0, 0, 100, 0.2);
  Box(&map, 0, 99.8, 100, 100);
  Box(&map, 0, 0, 0.2, 100);
  Box(&map, 99.8, 0, 100, 100);
  for (double x = 8; x < 95; x += 8) {  // pillars on an 8 m grid
    for (double y = 8; y < 95; y += 8) Box(&map, x - 0.3, y - 0.3, x + 0.3, y + 0.3);
  }
  for (double y = 20; y < 90; y += 24) Box(&map, 10, y, 45, y + 0.2);  // parking-row walls
  Box(&map, 60, 30, 62, 70);                                           // a ramp wall
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(5.0, 95.0), size(0.3, 2.5);
  for (int i = 0; i < 40; ++i) Disc(&map, pos(rng), pos(rng), size(rng));   // clutter
  for (int i = 0; i < 25; ++i) {
    const double x = pos(rng), y = pos(rng);
    Box(&map, x, y, x + size(rng) * 2, y + size(rng));
  }
  return map;
}

// CPU time of this process, ms: the machine is shared, so wall time alone overstates.
double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

}  // namespace

int main() {
  const GridMap map = GarageMap(7);
  vireloc::MappingPlannerOptions options;
  options.robot_radius_m = 0.3;
  vireloc::CoverageOptions coverage;
  coverage.spacing_m = 1.0;
  coverage.start_W = Eigen::Vector2d(2.0, 2.0);

  const double inflation_ms = vireloc::bench::MedianMs(3, [&] {
    auto planner = vireloc::MappingPlanner::Create(map, options);
    if (!planner.ok()) std::fprintf(stderr, "%s\n", planner.message().c_str());
  });
  vireloc::PathMetrics metrics;
  std::size_t poses = 0, notes = 0;
  std::vector<double> cpu_samples;
  const char* out_dir = std::getenv("VIRELOC_BENCH_OUT");  // optional: write the path + picture
  const double plan_ms = vireloc::bench::MedianMs(3, [&] {
    const double cpu_start = CpuMs();
    auto planner = vireloc::MappingPlanner::Create(map, options);
    auto path = planner->PlanCoverage(coverage);
    cpu_samples.push_back(CpuMs() - cpu_start);
    if (!path.ok()) {
      std::fprintf(stderr, "coverage failed: %s\n", path.message().c_str());
      return;
    }
    metrics = path->metrics;
    poses = path->poses.size();
    notes = path->notes.size();
    std::fprintf(stderr, "bench: coverage plan %.0f ms (cpu %.0f ms)\n", path->metrics.compute_time_ms,
                 cpu_samples.back());
    if (out_dir) {
      vireloc::SaveMappingPathJson(*path, std::string(out_dir) + "/planning_bench_path.json");
      planner->SavePicture(*path, std::string(out_dir) + "/planning_bench_path.png");
    }
  });
  std::sort(cpu_samples.begin(), cpu_samples.end());
  const double plan_cpu_ms = cpu_samples[cpu_samples.size() / 2];
  char extra[512];
  std::snprintf(extra, sizeof(extra),
                "\"coverage_plan_cpu_ms\": %.1f, \"inflation_ms\": %.1f, \"map_cells\": \"2000x2000\", \"resolution_m\": 0.05, "
                "\"spacing_m\": %.2f, \"coverage_radius_m\": %.2f, \"coverage_fraction\": %.4f, "
                "\"reachable_coverage_fraction\": %.4f, \"path_length_m\": %.1f, \"turns\": %d, "
                "\"total_rotation_rad\": %.1f, \"repeated_length_m\": %.1f, \"min_clearance_m\": %.3f, "
                "\"poses\": %zu, \"skipped_notes\": %zu",
                plan_cpu_ms, inflation_ms, coverage.spacing_m, metrics.coverage_radius_m, metrics.coverage_fraction,
                metrics.reachable_coverage_fraction, metrics.length_m, metrics.turns,
                metrics.total_rotation_rad, metrics.repeated_length_m, metrics.min_clearance_m, poses,
                notes);
  vireloc::bench::PrintJson("coverage_plan_ms", plan_ms, extra);
  return 0;
}
