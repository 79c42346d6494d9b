#include "sim/scenario/spec/scenario_loader.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "scratch_files.hpp"
#include "sim/scenario/evaluation/run_result.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

using ScratchDir = testing::LoaderScratchDir;

const char* kValid = R"(
name: test
scene: scene.yaml
rig: rig.yaml
seed: 42
features: both
top_k: 3
primary_localizer: {type: 2d, search_window_m: 4, search_window_deg: 20}
mapping:
  path: [[0, 0], [10, 0], [10, 5]]
  speed_mps: 0.8
  frame_rate_hz: 2
  lighting: day
relocalization:
  offset_m: 2.4
  attempts: 12
  lighting: {preset: dark, exposure: 0.5, lamps: {aisle: true}}
  scene_changes: [{label: car, fraction: 0.5, action: move, move_m: [1, 0]}]
detector: {box_noise_px: 3, miss_rate: 0.1}
thresholds:
  - {metric: success_rate, comparator: ">=", limit: 0.9}
  - {metric: objects.guess_error_m.p50, comparator: "<=", limit: 0.6}
)";

Result<ScenarioSpec> Parse(const ScratchDir& dir, const std::string& text,
                           const std::vector<ScenarioOverride>& overrides = {}) {
  return ParseScenario(text, dir.file("test.yaml"), overrides);
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

TEST_CASE("a valid scenario loads with every field", "[scenario]") {
  ScratchDir dir;
  const auto spec = Parse(dir, kValid);
  REQUIRE(spec.ok());
  CHECK(spec->name == "test");
  CHECK(spec->seed == 42);
  CHECK(spec->features == FeatureMode::kBoth);
  CHECK(spec->relocalizer.top_k == 3);
  CHECK(spec->relocalizer.points.top_k == 3);
  CHECK(spec->primary_localizer.grid.search.linear_window_m == 4.0);
  CHECK(spec->mapping.path.waypoints_W.size() == 3);
  CHECK(spec->mapping.path.waypoints_W[2].y() == 5.0);
  CHECK(spec->mapping.speed_mps == 0.8);
  REQUIRE(spec->relocalization.offset_m.has_value());
  CHECK(*spec->relocalization.offset_m == 2.4);
  CHECK(spec->relocalization.attempts == 12);
  CHECK(spec->relocalization.lighting.preset == LightingPreset::kDark);
  CHECK(spec->relocalization.lighting.exposure == 0.5);
  CHECK(spec->relocalization.lighting.lamp_groups.at("aisle"));
  REQUIRE(spec->relocalization.scene_changes.size() == 1);
  CHECK(spec->relocalization.scene_changes[0].action == SceneChange::Action::kMove);
  CHECK(spec->detector.miss_rate == 0.1);
  REQUIRE(spec->thresholds.size() == 2);
  CHECK(spec->thresholds[1].metric == "objects.guess_error_m.p50");
  CHECK(spec->scene_file == dir.file("scene.yaml"));
}

TEST_CASE("an unknown key names file, key path and value", "[scenario]") {
  ScratchDir dir;
  const auto spec = Parse(dir, Replace(kValid, "speed_mps: 0.8", "speed_mps: 0.8\n  sped_mps: 3"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains(dir.file("test.yaml")));
  CHECK_THAT(spec.message(), Catch::Contains("mapping.sped_mps = 3"));
  CHECK_THAT(spec.message(), Catch::Contains("unknown key"));
}

TEST_CASE("a wrong type names file, key path and value", "[scenario]") {
  ScratchDir dir;
  const auto spec = Parse(dir, Replace(kValid, "frame_rate_hz: 2", "frame_rate_hz: fast"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("test.yaml: mapping.frame_rate_hz = fast: must be a number"));
}

TEST_CASE("the object-shape switches are booleans, true unless set", "[scenario]") {
  // Each switch lands in the SDK option it names (objects_on_floor needs upright objects).
  using Reader = bool (*)(const ScenarioSpec&);
  const std::vector<std::pair<std::string, Reader>> switches = {
      {"upright_objects", [](const ScenarioSpec& s) { return s.mapper.objects.upright_objects; }},
      {"align_objects_to_walls", [](const ScenarioSpec& s) { return s.mapper.wall_prior.enabled; }},
      {"objects_on_floor",
       [](const ScenarioSpec& s) {
         return s.mapper.objects.objects_on_floor && s.relocalizer.objects.objects_on_floor;
       }},
      {"planar_base", [](const ScenarioSpec& s) { return s.relocalizer.objects.planar_base; }}};
  ScratchDir dir;
  const auto by_default = Parse(dir, kValid);
  REQUIRE(by_default.ok());
  for (const auto& [key, member] : switches) {
    INFO(key);
    CHECK(member(*by_default));
    const auto off = Parse(dir, Replace(kValid, "top_k: 3", "top_k: 3\n" + key + ": false"));
    REQUIRE(off.ok());
    CHECK_FALSE(member(*off));
    const auto wrong = Parse(dir, Replace(kValid, "top_k: 3", "top_k: 3\n" + key + ": sometimes"));
    REQUIRE_FALSE(wrong.ok());
    CHECK_THAT(wrong.message(), Catch::Contains(key + " = sometimes: must be true or false"));
  }
}

TEST_CASE("out-of-range values and bad choices are rejected", "[scenario]") {
  ScratchDir dir;
  auto spec = Parse(dir, Replace(kValid, "speed_mps: 0.8", "speed_mps: -1"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("mapping.speed_mps = -1: must be in (0, 5]"));
  spec = Parse(dir, Replace(kValid, "features: both", "features: lines"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(),
             Catch::Contains("features = lines: must be one of: points, objects, both"));
  spec = Parse(dir, Replace(kValid, "metric: success_rate", "metric: succes_rate"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("thresholds[0].metric = succes_rate"));
  spec = Parse(dir, Replace(kValid, "lighting: day", "lighting: noon"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("mapping.lighting = noon: must be one of"));
}

TEST_CASE("the detector loader reads box noise and confusion groups and false positives strictly",
          "[scenario][loader][detector]") {
  ScratchDir dir;
  const std::string detector = "detector: {box_noise_px: 3, miss_rate: 0.1}";
  const auto with = [&](const std::string& yaml) {
    return Parse(dir, Replace(kValid, detector, "detector: " + yaml));
  };
  auto spec = Parse(dir, kValid);
  REQUIRE(spec.ok());
  CHECK(spec->detector.confusion.size() == DefaultConfusionGroups().size());
  CHECK(spec->detector.box_noise_fraction == SimulatedDetectorOptions{}.box_noise_fraction);

  spec = with(
      "{box_noise_px: 2, box_noise_fraction: 0.03, random_false_positive_share: 0.5, "
      "confusion: [{labels: [desk, table], rate: 0.1}, {labels: [car, van, truck], rate: 0}], "
      "confusion_scale: 0.5}");
  REQUIRE(spec.ok());
  CHECK(spec->detector.box_noise_px == 2.0);
  CHECK(spec->detector.box_noise_fraction == 0.03);
  CHECK(spec->detector.random_false_positive_share == 0.5);
  CHECK(spec->detector.confusion_scale == 0.5);
  REQUIRE(spec->detector.confusion.size() == 2);
  CHECK(spec->detector.confusion[0].labels == std::vector<std::string>{"desk", "table"});
  CHECK(spec->detector.confusion[0].rate == 0.1);
  CHECK(spec->detector.confusion[1].labels.size() == 3);
  spec = with("{confusion: []}");  // no groups: labels are always right
  REQUIRE(spec.ok());
  CHECK(spec->detector.confusion.empty());

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{confusion: [{labels: [desk, table], rate: 0.7}]}",
       "test.yaml: detector.confusion[0].rate = 0.7: must be in [0, 0.5]"},
      {"{confusion: [{labels: [desk, table], rates: 0.1}]}",
       "test.yaml: detector.confusion[0].rates = 0.1: unknown key"},
      {"{confusion: [{labels: desk, rate: 0.1}]}",
       "test.yaml: detector.confusion[0].labels = desk: must be a list of at least two distinct"},
      {"{confusion: [{labels: [desk, desk], rate: 0.1}]}",
       "detector.confusion[0].labels = [desk, desk]: must be a list of at least two distinct"},
      {"{confusion: [{labels: [desk, [table]], rate: 0.1}]}", "detector.confusion[0].labels"},
      {"{confusion: [{labels: [desk, table]}]}",
       "detector.confusion[0].rate = (missing): is required"},
      {"{confusion: [[desk, table]]}", "detector.confusion[0] = [desk, table]: must be a mapping"},
      {"{confusion: {desk: table}}",
       "test.yaml: detector.confusion = {desk: table}: must be a list"},
      {"{confusion: [{labels: [desk, table], rate: 0.3}, {labels: [desk, chair], rate: 0.3}]}",
       "test.yaml: detector.confusion: label 'desk' sums to rate 0.6 over its groups: must be <= "
       "0.5"},
      {"{confusion_scale: -1}", "test.yaml: detector.confusion_scale = -1: must be in [0, 10]"},
      {"{confusion_scales: 1}", "test.yaml: detector.confusion_scales = 1: unknown key"},
      {"{box_noise_fraction: 0.9}",
       "test.yaml: detector.box_noise_fraction = 0.9: must be in [0, 0.5]"},
      {"{random_false_positive_share: 2}",
       "test.yaml: detector.random_false_positive_share = 2: must be in [0, 1]"},
  };
  for (const auto& [yaml, message] : bad) {
    INFO(yaml);
    spec = with(yaml);
    REQUIRE_FALSE(spec.ok());
    CHECK_THAT(spec.message(), Catch::Contains(message));
  }
}

TEST_CASE("a missing scene file is named with the path looked for", "[scenario]") {
  ScratchDir dir;
  const auto spec = Parse(dir, Replace(kValid, "scene: scene.yaml", "scene: nowhere.yaml"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("scene = nowhere.yaml: file not found"));
}

TEST_CASE("offset and kidnap are mutually exclusive and one is required", "[scenario]") {
  ScratchDir dir;
  auto spec = Parse(dir, Replace(kValid, "offset_m: 2.4", "offset_m: 2.4\n  kidnap: {count: 5}"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("exactly one of"));
  spec = Parse(dir, Replace(kValid, "offset_m: 2.4", "kidnap: {count: 5, clearance_m: 0.3}"));
  REQUIRE(spec.ok());
  CHECK(spec->relocalization.kidnap_count == 5);
  CHECK_FALSE(spec->relocalization.offset_m.has_value());
  CHECK_FALSE(spec->relocalization.kidnap_max_path_distance_m.has_value());
  spec = Parse(dir, Replace(kValid, "offset_m: 2.4", "kidnap: {count: 5, max_path_distance_m: 4}"));
  REQUIRE(spec.ok());
  CHECK(spec->relocalization.kidnap_max_path_distance_m == 4.0);
  spec =
      Parse(dir, Replace(kValid, "offset_m: 2.4", "kidnap: {count: 5, max_path_distance_m: -1}"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("relocalization.kidnap.max_path_distance_m = -1"));
}

TEST_CASE("planner paths are read with their options", "[scenario]") {
  ScratchDir dir;
  auto spec = Parse(dir, Replace(kValid, "path: [[0, 0], [10, 0], [10, 5]]",
                                 "path: {planner: lane, start: [0, 0], goal: [30, 0], inflation_m: 0.4}"));
  REQUIRE(spec.ok());
  CHECK(spec->mapping.path.source == PathSpec::Source::kLane);
  CHECK(spec->mapping.path.goal_W->x() == 30.0);
  spec = Parse(dir, Replace(kValid, "path: [[0, 0], [10, 0], [10, 5]]", "path: {planner: lane, start: [0, 0]}"));
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("needs `start` and `goal`"));
}

TEST_CASE("set overrides are applied and validated like file values", "[scenario]") {
  ScratchDir dir;
  auto spec = Parse(dir, kValid, {{"relocalization.offset_m", "0.8"}, {"seed", "9"}, {"relocalization.lighting", "day"}});
  REQUIRE(spec.ok());
  CHECK(*spec->relocalization.offset_m == 0.8);
  CHECK(spec->seed == 9);
  CHECK(spec->relocalization.lighting.preset == LightingPreset::kDay);
  spec = Parse(dir, kValid, {{"mapping.speed", "1"}});
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("mapping.speed = 1: unknown key"));
  CHECK_FALSE(ParseOverride("noequals").ok());
  const auto parsed = ParseOverride("a.b=[1, 2]");
  REQUIRE(parsed.ok());
  CHECK(parsed->key_path == "a.b");
  CHECK(parsed->value == "[1, 2]");
}

TEST_CASE("YAML syntax errors and non-mapping files are reported", "[scenario]") {
  ScratchDir dir;
  auto spec = Parse(dir, "scene: [unclosed");
  REQUIRE_FALSE(spec.ok());
  CHECK_THAT(spec.message(), Catch::Contains("not valid YAML: syntax error at line"));
  spec = Parse(dir, "- just\n- a list\n");
  REQUIRE_FALSE(spec.ok());
  CHECK_FALSE(LoadScenario(dir.file("does_not_exist.yaml")).ok());
}

}  // namespace
}  // namespace vireloc::sim

namespace vireloc::sim {
namespace {

TEST_CASE("a threshold may be declared an expected failure with its reason",
          "[scenario][expected_failure]") {
  ScratchDir dir;
  const std::string limit = R"(limit: 0.6})";
  const auto declared =
      Parse(dir, Replace(kValid, limit,
                         R"x(limit: 0.6, expected_failure: "rows of like desks (issue 19)"})x"));
  REQUIRE(declared.ok());
  REQUIRE(declared->thresholds.size() == 2);
  CHECK(declared->thresholds[0].expected_failure.empty());
  CHECK(declared->thresholds[1].expected_failure == "rows of like desks (issue 19)");
  const auto empty = Parse(dir, Replace(kValid, limit, R"(limit: 0.6, expected_failure: ""})"));
  REQUIRE_FALSE(empty.ok());
  CHECK_THAT(empty.message(),
             Catch::Contains("thresholds[1].expected_failure") && Catch::Contains("must say why"));

  // A declared failure does not fail the run; an undeclared one does.
  RunResult result;
  result.thresholds = {{declared->thresholds[0], 0.95, true},
                       {declared->thresholds[1], 1.02, false}};
  CHECK(result.AllThresholdsPass());
  result.thresholds[0].pass = false;
  CHECK_FALSE(result.AllThresholdsPass());
}

}  // namespace
}  // namespace vireloc::sim

namespace vireloc::sim {
namespace {

TEST_CASE("seeds: lists the seeds a run pools", "[scenario][seeds]") {
  ScratchDir dir;
  const auto three = Parse(dir, Replace(kValid, "seed: 42", "seed: 42\nseeds: [1, 2, 3]"));
  REQUIRE(three.ok());
  CHECK(three->seeds == std::vector<std::uint64_t>{1, 2, 3});
  const auto none = Parse(dir, kValid);
  REQUIRE(none.ok());
  CHECK(none->seeds.empty());
  const auto twice = Parse(dir, Replace(kValid, "seed: 42", "seed: 42\nseeds: [1, 1]"));
  REQUIRE_FALSE(twice.ok());
  CHECK_THAT(twice.message(), Catch::Contains("seeds") && Catch::Contains("twice"));
  const auto text = Parse(dir, Replace(kValid, "seed: 42", "seed: 42\nseeds: [1, \"2\"]"));
  REQUIRE_FALSE(text.ok());
  CHECK_THAT(text.message(), Catch::Contains("non-negative integers"));
}

}  // namespace
}  // namespace vireloc::sim
