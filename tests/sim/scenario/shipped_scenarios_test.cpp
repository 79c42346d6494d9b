// Every scenario file shipped under scenarios/ (not the rigs) loads and validates.
#include <catch2/catch.hpp>
#include <filesystem>

#include "sim/scenario/spec/scenario_loader.hpp"
#include "sim/scenario/sweep/sweep.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

TEST_CASE("every shipped scenario file loads", "[scenario][files]") {
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(VIRELOC_SOURCE_DIR) / "scenarios")) {
    const fs::path path = entry.path();
    if (path.extension() != ".yaml" || path.string().find("/rigs/") != std::string::npos) continue;
    INFO(path.string());
    const auto spec = LoadScenario(path.string());
    CHECK(spec.ok());
    if (spec.ok()) CHECK_FALSE(spec->name.empty());
    ++count;
  }
  CHECK(count >= 10);
}

TEST_CASE("sweep axes and their cross product", "[scenario][sweep]") {
  const auto axis = ParseSweepAxis("mapping.path=[[0,0],[5,0]],[[1,1],[2,2]]");
  REQUIRE(axis.ok());
  REQUIRE(axis->values.size() == 2);
  CHECK(axis->values[1] == "[[1,1],[2,2]]");
  CHECK_FALSE(ParseSweepAxis("novalue").ok());
  CHECK_FALSE(ParseSweepAxis("k=a,,b").ok());
  const auto lighting = ParseSweepAxis("relocalization.lighting=day,dark");
  const auto seed = ParseSweepAxis("seed=1,2,3");
  REQUIRE(lighting.ok());
  REQUIRE(seed.ok());
  const auto runs = CrossProduct({*lighting, *seed});
  REQUIRE(runs.size() == 6);
  CHECK(runs[0].folder == "relocalization.lighting=day__seed=1");
  CHECK(runs[5].folder == "relocalization.lighting=dark__seed=3");
  CHECK(runs[4].overrides[0].value == "dark");
  CHECK(runs[4].overrides[1].value == "2");
  SweepRunResult failed;
  failed.run = runs[0];
  const std::string csv = SweepCsv({*lighting, *seed}, {failed});
  CHECK(csv.rfind("run,relocalization.lighting,seed,exit_code", 0) == 0);
  CHECK(csv.find("relocalization.lighting=day__seed=1,day,1,2") != std::string::npos);
  CHECK(SweepHtml("s", {*lighting}, {failed}).find("failed") != std::string::npos);
}

}  // namespace
}  // namespace vireloc::sim
