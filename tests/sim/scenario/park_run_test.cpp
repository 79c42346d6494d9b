// The 3D path end to end: `vireloc run scenarios/fast/park_points_fast.yaml` maps the
// park with the 32-beam LiDAR, saves lidar_map.pcd, relocalizes with NDT from it and
// reports, twice with the same result; and the 3d-specific bad input exits 2 naming
// file and key.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "scratch_files.hpp"
#include <nlohmann/json.hpp>

#include "sim/localizer/ndt_point_cloud_3d.hpp"
#include "sim/scenario/scenario_runner.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

using testing::CliResult;
using testing::kCli;
using testing::kSource;
using testing::ReadText;
using testing::RunCli;
const std::string kScenario = kSource + "/scenarios/fast/park_points_fast.yaml";

fs::path ScratchDir(const std::string& name) { return testing::FreshDir("vireloc_park_run_", name); }

}  // namespace

TEST_CASE("vireloc run: park with the 3D LiDAR and NDT", "[scenario][run][ndt]") {
  REQUIRE(fs::exists(kCli));
  const fs::path dir = ScratchDir("points");
  const CliResult run = RunCli({"run", kScenario, "--out", (dir / "out").string()}, dir / "log");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);  // a fast ctest scenario holds its thresholds
  const fs::path out = dir / "out";
  const auto summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  CHECK(summary["attempts"] == 4);
  CHECK(summary["mapping"]["grid_map"] == kPointCloudMapFile);
  CHECK_FALSE(fs::exists(out / kGridMapFile));
  // The saved cloud loads back whole and covers the mapped stretch of road.
  auto cloud = LoadPointCloudPcd((out / kPointCloudMapFile).string());
  REQUIRE(cloud.ok());
  CHECK(cloud->size() > 10000);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
  for (const Eigen::Vector3d& p_W : *cloud) {
    low = low.cwiseMin(p_W);
    high = high.cwiseMax(p_W);
  }
  CHECK(low.x() < -30.0);
  CHECK(high.x() > 10.0);
  // Every attempt that got a guess within a few metres is verified by NDT to within
  // the success tolerance: the stand-in converges from where the add-on puts it.
  int near_guesses = 0, localized = 0;
  std::istringstream rows(ReadText(out / "attempts.csv"));
  std::string header;
  std::getline(rows, header);
  for (std::string row; std::getline(rows, row);) {
    std::vector<std::string> cells;
    std::stringstream fields(row);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() >= 16);
    // Columns: ..., 6 top_guess_error_m, ..., 15 success.
    if (!cells[6].empty() && std::stod(cells[6]) < 4.0) {
      ++near_guesses;
      localized += cells[15] == "1" ? 1 : 0;
    }
  }
  CHECK(near_guesses >= 3);
  CHECK(localized == near_guesses);
  const std::string report = ReadText(out / "report.html");
  CHECK_THAT(report, Catch::Contains("<svg"));
  CHECK_THAT(report, Catch::Contains("LiDAR map:"));

  // Same seed, same summary (timing aside) and the same saved cloud, byte for byte.
  const CliResult again = RunCli({"run", kScenario, "--out", (dir / "again").string()}, dir / "log_again");
  REQUIRE(again.exit_code == run.exit_code);
  auto summary_again = nlohmann::json::parse(ReadText(dir / "again" / "summary.json"));
  auto summary_first = summary;
  summary_first.erase(kTimingKey);
  summary_first.erase("time_ms_p50");  // wall-clock, like the timing block
  summary_again.erase(kTimingKey);
  summary_again.erase("time_ms_p50");
  CHECK(summary_first.dump() == summary_again.dump());
  CHECK(ReadText(out / kPointCloudMapFile) == ReadText(dir / "again" / kPointCloudMapFile));
}

TEST_CASE("vireloc run: a 3d scenario with a planner path or without a 3D LiDAR exits 2", "[scenario][run][ndt]") {
  REQUIRE(fs::exists(kCli));
  const fs::path dir = ScratchDir("bad");
  std::string text = ReadText(kScenario);
  const auto replace = [&](std::string body, const std::string& from, const std::string& to) {
    const auto at = body.find(from);
    REQUIRE(at != std::string::npos);
    return body.replace(at, from.size(), to);
  };
  text = replace(text, "scene: ../../scenes/", "scene: " + kSource + "/scenes/");
  text = replace(text, "rig: ../rigs/", "rig: " + kSource + "/scenarios/rigs/");
  const fs::path planner = dir / "planner.yaml";
  std::ofstream(planner) << replace(text, "path: [[-30, -1.5], [10, -1.5]]",
                                    "path: {planner: lane, start: [-30, -1.5], goal: [10, -1.5]}");
  CliResult result = RunCli({"run", planner.string(), "--out", (dir / "planner").string()}, dir / "log");
  INFO(result.output);
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.output, Catch::Contains(planner.string()));
  CHECK_THAT(result.output, Catch::Contains("mapping.path: the mapping planners plan on the 2D survey grid"));
  const fs::path planar = dir / "planar.yaml";
  std::ofstream(planar) << replace(text, "/scenarios/rigs/outdoor.yaml", "/scenarios/rigs/forward_upward.yaml");
  result = RunCli({"run", planar.string(), "--out", (dir / "planar").string()}, dir / "log");
  INFO(result.output);
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.output, Catch::Contains("forward_upward.yaml: lidars: the 3d primary localizer needs a multi-beam"));
}

}  // namespace vireloc::sim
